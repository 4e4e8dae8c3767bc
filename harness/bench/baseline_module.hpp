#pragma once
/// The baselines of `kinsim bench core` (PCL 1.13, Open3D 0.16) are shared modules beside the
/// kinsim executable, loaded with dlopen when the benchmark first needs one. Linking them into
/// the executable would make every command, `kinsim normals` included, load PCL, VTK, Open3D
/// and their hundreds of shared libraries at process start.

#include <string>

namespace kinsim::harness {

/// The entry point `symbol` of module `name` (kinsim_NAME_baseline.so), looked for in
/// $KINSIM_BASELINE_DIR when set, beside the executable (the build tree) and in the installed
/// module folder (../lib/kinsim from the executable); null with `why` set when no module loads
/// or it lacks the symbol. A loaded module stays loaded until the process ends.
void* baseline_entry(const std::string& name, const char* symbol, std::string& why);

}  // namespace kinsim::harness
