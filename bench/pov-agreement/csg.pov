// POV-Ray side of csg.ray (see there).
#version 3.7;
#include "rayshade.inc"
#include "transforms.inc"

RayshadeCamera(<1, -13, 6>, <0, 0, 0.8>, <0, 0, 1>, 45, 0, 200, 150)

#declare Red     = Flat(<1, 0, 0>)
#declare Green   = Flat(<0, 1, 0>)
#declare Blue    = Flat(<0, 0, 1>)
#declare Yellow  = Flat(<1, 1, 0>)
#declare Cyan    = Flat(<0, 1, 1>)
#declare Magenta = Flat(<1, 0, 1>)
#declare White   = Flat(<1, 1, 1>)
#declare Orange  = Flat(<1, 0.5, 0>)
#declare Purple  = Flat(<0.5, 0, 1>)
#declare Grey    = Flat(<0.5, 0.5, 0.5>)
#declare Lime    = Flat(<0.5, 1, 0>)
#declare Pink    = Flat(<1, 0.5, 0.5>)

// Rayshade's torus r_swept r_tube centre axis: POV-Ray's torus lies around
// its y axis, turned onto the axis, then moved.
#macro Torus(R, Rt, Centre, Axis)
  torus { R, Rt sturm Reorient_Trans(y, Axis) translate Centre
#end

union {
  sphere { <-4, 2, 1.5>, 1.2 texture { Red } }
  box { <-5.2, 1, 0.3>, <-3.2, 3, 1.2> texture { Green } }
}
intersection {
  sphere { <0, 2, 1.5>, 1.35 texture { Blue } }
  box { <-1, 1, 0.5>, <1, 3, 2.5> texture { Yellow } }
}
difference {
  box { <3, 1, 0.5>, <5, 3, 2.5> texture { Cyan } }
  sphere { <3.2, 1.2, 2.3>, 1.2 texture { Magenta } }
}
difference {
  sphere { <-3.5, -2, 0.5>, 1.3 texture { White } }
  box { <-3.5, -3.5, 0.5>, <-1.8, -0.5, 2.5> texture { Orange } }
}
intersection {
  Torus(1.6, 0.5, <0.3, -2, 0.3>, <0, 0, 1>) texture { Purple } }
  box { <-1.9, -4.2, -0.5>, <0.6, 0, 1.5> texture { Grey } }
}
difference {
  Torus(1, 0.45, <4, -2, 0.6>, <0, -1, 1>) texture { Lime } }
  sphere { <4.6, -2.6, 1.2>, 0.7 texture { Pink } }
}
