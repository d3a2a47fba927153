// An irregular axisymmetric kidney stone for docs/tutorials/02-stone-from-gmsh.md: its (x, r)
// half section, 8 mm long and up to 3.4 mm in radius, with the proximal tip at x = 0 on the axis.
// No mesh command: shockfrac meshes it through the Gmsh API at solid.h (triangles).
// Coordinates in metres. Physical groups (the names shockfrac reads):
//   proximal, distal: the wetted outline (facing the incoming wave, and behind);
//   axis: the segment on r = 0 (not loaded, the axis of revolution);
//   stone: the surface (optional, for Gmsh's own views).
mm = 1e-3;
Point(1) = {0.0 * mm, 0.0 * mm, 0};
Point(2) = {0.35 * mm, 1.5 * mm, 0};
Point(3) = {1.4 * mm, 2.8 * mm, 0};
Point(4) = {2.9 * mm, 3.4 * mm, 0};
Point(5) = {4.3 * mm, 2.9 * mm, 0};
Point(6) = {5.5 * mm, 3.2 * mm, 0};
Point(7) = {6.9 * mm, 2.5 * mm, 0};
Point(8) = {7.7 * mm, 1.3 * mm, 0};
Point(9) = {8.0 * mm, 0.0 * mm, 0};
Spline(1) = {1, 2, 3, 4};      // proximal outline, from the tip to the widest point
Spline(2) = {4, 5, 6, 7, 8, 9}; // distal outline, down to the axis
Line(3) = {9, 1};              // the axis
Curve Loop(1) = {1, 2, 3};     // either orientation is accepted
Plane Surface(1) = {1};
Physical Curve("proximal") = {1};
Physical Curve("distal") = {2};
Physical Curve("axis") = {3};
Physical Surface("stone") = {1};
