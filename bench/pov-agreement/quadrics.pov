// POV-Ray side of quadrics.ray (see there).
#version 3.7;
#include "rayshade.inc"
#include "transforms.inc"

RayshadeCamera(<2, -14, 3>, <0, 0, 0.5>, <0, 0, 1>, 45, 0, 200, 150)

#declare Grey    = Flat(<0.5, 0.5, 0.5>)
#declare Red     = Flat(<1, 0, 0>)
#declare Green   = Flat(<0, 1, 0>)
#declare Blue    = Flat(<0, 0, 1>)
#declare Yellow  = Flat(<1, 1, 0>)
#declare Cyan    = Flat(<0, 1, 1>)
#declare Magenta = Flat(<1, 0, 1>)
#declare Orange  = Flat(<1, 0.5, 0>)

// POV-Ray's plane is { normal, distance from the origin along it }.
plane { <0, 0, 1>, -1 texture { Grey } }
sphere { <-3, 1, 0.5>, 1.5 texture { Red } }
// x^2/4 + y^2 + z^2/0.36 - 1 = 0: the unit sphere scaled 2 1 0.6.
quadric {
  <1 / 4, 1, 1 / 0.36>, <0, 0, 0>, <0, 0, 0>, -1
  texture { Green }
  Axis_Rotate_Trans(<1, 1, 0>, 30)
  translate <1, 2, 1.5>
}
box { <2, -2, -1>, <4, 0, 0.8> texture { Blue } }
disc { <3.5, -3.5, 2.6>, <0.3, -1, 0.5>, 1 texture { Yellow } }
sphere { 0, 1 texture { Cyan } scale <0.5, 0.5, 2> translate <-5.5, 3, 1> }
sphere { <-0.5, -4, -1.2>, 0.8 texture { Magenta } }
sphere { <-2, -1, 2>, 0.5 texture { Orange } scale <1.5, 1, 1> }
