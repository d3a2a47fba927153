// Gmsh .geo scripts of a sphere of radius R touching x = 0 on the axis, without a mesh command:
// the axisymmetric half disc (either curve-loop orientation), the 3D 90-degree slice, the half
// sphere z >= 0 (fluid.grid.symmetry: [z]) and the whole 3D sphere (fluid.grid.symmetry: []).
#pragma once

#include <filesystem>
#include <fmt/format.h>
#include <fstream>

namespace shockfrac::test {

inline void write_axisymmetric_sphere_geo(const std::filesystem::path& path, double R,
                                          bool reversed) {
  std::ofstream(path) << fmt::format(R"(R = {};
Point(1) = {{0, 0, 0}};
Point(2) = {{R, 0, 0}};
Point(3) = {{R, R, 0}};
Point(4) = {{2 * R, 0, 0}};
Circle(1) = {{1, 2, 3}};
Circle(2) = {{3, 2, 4}};
Line(3) = {{4, 1}};
Curve Loop(1) = {};
Plane Surface(1) = {{1}};
Physical Curve("proximal") = {{1}};
Physical Curve("distal") = {{2}};
Physical Curve("axis") = {{3}};
Physical Surface("stone") = {{1}};
)",
                                     R, reversed ? "{-3, -2, -1}" : "{1, 2, 3}");
}

inline void write_sphere_slice_geo(const std::filesystem::path& path, double R) {
  std::ofstream(path) << fmt::format(R"(SetFactory("OpenCASCADE");
R = {};
Sphere(1) = {{R, 0, 0, R}};
Box(2) = {{0, 0, 0, 2 * R, R, R}};
BooleanIntersection(3) = {{ Volume{{1}}; Delete; }}{{ Volume{{2}}; Delete; }};
e = 1e-3 * R;
sy() = Surface In BoundingBox{{-e, -e, -e, 2 * R + e, e, R + e}};
sz() = Surface In BoundingBox{{-e, -e, -e, 2 * R + e, R + e, e}};
wet() = Surface{{:}};
wet() -= sy();
wet() -= sz();
Physical Surface("symmetry_y") = {{sy()}};
Physical Surface("symmetry_z") = {{sz()}};
Physical Surface("wetted") = {{wet()}};
Physical Volume("stone") = {{3}};
)",
                                     R);
}

inline void write_half_sphere_geo(const std::filesystem::path& path, double R) {
  std::ofstream(path) << fmt::format(R"(SetFactory("OpenCASCADE");
R = {};
Sphere(1) = {{R, 0, 0, R}};
Box(2) = {{0, -R, 0, 2 * R, 2 * R, R}};
BooleanIntersection(3) = {{ Volume{{1}}; Delete; }}{{ Volume{{2}}; Delete; }};
e = 1e-3 * R;
sz() = Surface In BoundingBox{{-e, -R - e, -e, 2 * R + e, R + e, e}};
wet() = Surface{{:}};
wet() -= sz();
Physical Surface("symmetry_z") = {{sz()}};
Physical Surface("wetted") = {{wet()}};
Physical Volume("stone") = {{3}};
)",
                                     R);
}

inline void write_whole_sphere_geo(const std::filesystem::path& path, double R) {
  std::ofstream(path) << fmt::format(R"(SetFactory("OpenCASCADE");
Sphere(1) = {{{0}, 0, 0, {0}}};
Physical Surface("wetted") = {{Surface{{:}}}};
Physical Volume("stone") = {{1}};
)",
                                     R);
}

} // namespace shockfrac::test
