// POV-Ray side of polygons.ray (see there). POV-Ray closes a polygon by
// repeating its first point.
#version 3.7;
#include "rayshade.inc"
#include "transforms.inc"

RayshadeCamera(<1, -12, 4>, <0, 0, 1>, <0, 0, 1>, 50, 0, 200, 150)

#declare Red     = Flat(<1, 0, 0>)
#declare Green   = Flat(<0, 1, 0>)
#declare Blue    = Flat(<0, 0, 1>)
#declare Yellow  = Flat(<1, 1, 0>)
#declare Magenta = Flat(<1, 0, 1>)
#declare Cyan    = Flat(<0, 1, 1>)
#declare White   = Flat(<1, 1, 1>)
#declare Orange  = Flat(<1, 0.5, 0>)
#declare Purple  = Flat(<0.5, 0, 1>)
#declare Grey    = Flat(<0.5, 0.5, 0.5>)

triangle { <-6, 0, 0>, <-3, 0, 0.5>, <-4.5, 1, 3.5> texture { Red } }
triangle { <-2.5, -1, -1>, <-0.5, -2, -1.5>, <-2, 0, 1> texture { Green } }
polygon {
  6, <3, 0, 0>, <2, -1, 2>, <0.5, 0, 2.5>, <0, 1.5, 1.5>, <1.5, 1.5, 0>, <3, 0, 0>
  texture { Blue }
}
polygon {
  8, <1, 0.875, 2.25>, <3.5, 0.875, 2.25>, <3.5, 1.125, 1.75>, <4.75, 0.75, 2.5>,
     <3.5, 0.375, 3.25>, <3.5, 0.625, 2.75>, <1, 0.625, 2.75>, <1, 0.875, 2.25>
  texture { Yellow }
}
polygon {
  9, <0, 1, 0>, <0.25, 0.25, 0>, <1, 0, 0>, <0.25, -0.25, 0>, <0, -1, 0>,
     <-0.25, -0.25, 0>, <-1, 0, 0>, <-0.25, 0.25, 0>, <0, 1, 0>
  texture { Magenta }
  scale <1.5, 1.5, 1>
  Axis_Rotate_Trans(<1, 0.5, 0>, 80)
  translate <-1, -3, 3.5>
}
union {
  triangle { <2, -3, -1>, <4, -2, -1>, <3, -3, 0.5> texture { Cyan } }
  triangle { <2, -3, -1>, <3, -3, 0.5>, <2.5, -1, 0> texture { White } }
  triangle { <4, -2, -1>, <2.5, -1, 0>, <3, -3, 0.5> texture { Orange } }
  triangle { <2, -3, -1>, <2.5, -1, 0>, <4, -2, -1> texture { Purple } }
}
polygon {
  5, <-6, 3, -2.5>, <-6, 3, -1>, <6, 3, -1>, <6, 3, -2.5>, <-6, 3, -2.5>
  texture { Grey }
}
