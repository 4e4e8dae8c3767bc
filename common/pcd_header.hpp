#pragma once
/// The one PCD header formatter: the text PCL 1.13's PCDWriter::generateHeader writes before
/// binary data, so that every PCD file kinsim writes is byte-identical to PCL's for the same
/// points.

#include <cstddef>
#include <cstdio>
#include <string>
#include <vector>

namespace kinsim {

/// One field of a point: its name, TYPE (F, U or I), SIZE in bytes and COUNT.
struct PcdField {
  std::string name;
  char type = 'F';
  int size = 4;
  int count = 1;
};

/// A header number as PCL prints it: a float through a default std::ostream (%g, precision 6).
inline std::string pcd_number(float value) {
  char text[32];
  std::snprintf(text, sizeof(text), "%g", static_cast<double>(value));
  return text;
}

/// The header up to and including "DATA binary\n" ("DATA binary_compressed\n" when
/// `compressed`). `viewpoint` is VIEWPOINT's tx ty tz qw qx qy qz, as PCL keeps them (float).
inline std::string pcd_binary_header(const std::vector<PcdField>& fields, std::size_t width,
                                     std::size_t height, std::size_t points,
                                     const float (&viewpoint)[7], bool compressed = false) {
  std::string names, sizes, types, counts, view;
  for (const PcdField& f : fields) {
    names += " " + f.name;
    sizes += " " + std::to_string(f.size);
    types += std::string(" ") + f.type;
    counts += " " + std::to_string(f.count);
  }
  for (const float v : viewpoint) view += " " + pcd_number(v);
  return "# .PCD v0.7 - Point Cloud Data file format\nVERSION 0.7\nFIELDS" + names + "\nSIZE" +
         sizes + "\nTYPE" + types + "\nCOUNT" + counts + "\nWIDTH " + std::to_string(width) +
         "\nHEIGHT " + std::to_string(height) + "\nVIEWPOINT" + view + "\nPOINTS " +
         std::to_string(points) + (compressed ? "\nDATA binary_compressed\n" : "\nDATA binary\n");
}

}  // namespace kinsim
