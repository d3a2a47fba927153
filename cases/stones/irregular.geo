// An irregular stone (issue 18): a flattened ellipsoid fused with a smaller lobe off its axis, no
// symmetry plane (run it in the full domain, fluid.grid.symmetry: []). Lengths in metres; the
// proximal tip touches x = 0. shockfrac meshes it at solid.h (no mesh command needed here).
SetFactory("OpenCASCADE");
Sphere(1) = {3.5e-3, 0, 0, 3.5e-3};
Dilate {{3.5e-3, 0, 0}, {1.0, 0.8, 0.7}} { Volume{1}; }
Sphere(2) = {5.5e-3, 1.5e-3, 0.8e-3, 2.2e-3};
BooleanUnion(3) = { Volume{1}; Delete; }{ Volume{2}; Delete; };
Physical Surface("wetted") = {Surface{:}};
Physical Volume("stone") = {3};
