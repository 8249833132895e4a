// A user mesh for the file reader test: 4 x 2 km box, 2 km fault, physical groups.
h = 100;
Point(1) = {-2000, -1000, 0, 4*h}; Point(2) = {2000, -1000, 0, 4*h};
Point(3) = {2000, 1000, 0, 4*h};   Point(4) = {-2000, 1000, 0, 4*h};
Point(5) = {-1000, 0, 0, h};       Point(6) = {1000, 0, 0, h};
Line(1) = {1, 2}; Line(2) = {2, 3}; Line(3) = {3, 4}; Line(4) = {4, 1};
Line(5) = {5, 6};
Curve Loop(1) = {1, 2, 3, 4};
Plane Surface(1) = {1};
Curve{5} In Surface{1};
Physical Curve("fault", 100) = {5};
Physical Curve("bottom", 2) = {1};
Physical Curve("right", 1) = {2};
Physical Curve("top", 3) = {3};
Physical Curve("left", 4) = {4};
Physical Surface("domain") = {1};
Mesh.Algorithm = 6;
