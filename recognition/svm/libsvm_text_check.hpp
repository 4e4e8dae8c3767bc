#pragma once
/// libsvm's svm_load_model trusts its input: counts that disagree with the lines present make it
/// read past its arrays. Model files are untrusted, so their libsvm section is checked here first.

#include <cstddef>
#include <string>

namespace kinsim::recognition {

/// Throws std::runtime_error naming the first inconsistency of a libsvm model text (an RBF C-SVC
/// as SvmClassifier saves it, features 1..dims), or returns when svm_load_model can read it.
void check_libsvm_text(const std::string& text, std::size_t dims);

}  // namespace kinsim::recognition
