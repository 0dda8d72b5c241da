// POV-Ray side of open-shapes.ray (see there). Rayshade's cylinders and
// cones have no end caps: `open` here.
#version 3.7;
#include "rayshade.inc"

RayshadeCamera(<3, -11, 7>, <0, 0, 0.3>, <-0.3, 0, 1>, 50, 40, 200, 150)

#declare Orange  = Flat(<1, 0.5, 0>)
#declare Red     = Flat(<1, 0, 0>)
#declare Green   = Flat(<0, 1, 0>)
#declare Blue    = Flat(<0, 0, 1>)
#declare Magenta = Flat(<1, 0, 1>)
#declare Yellow  = Flat(<1, 1, 0>)
#declare White   = Flat(<1, 1, 1>)
#declare Purple  = Flat(<0.5, 0, 1>)
#declare Cyan    = Flat(<0, 1, 1>)

disc { <0, 0, -1>, <0, 0, 1>, 5.5 texture { Orange } }
cylinder { <-4, 0.5, -1>, <-4, 0.5, 2.5>, 0.8 open texture { Red } }
cylinder { <-2.5, -2, -0.5>, <0, 2, 2.5>, 0.5 open texture { Green } }
cone { <1.5, 0, -1>, 1.2, <1.5, 0, 2>, 0.5 open texture { Blue } }
disc { <1.5, 0, 2>, <0, 0, 1>, 0.5 texture { Magenta } }
cone { <4, 1.5, -1>, 1, <3.5, 0.5, 2.5>, 0 open texture { Yellow } }
cone { <-1, -3.5, -1>, 0.2, <-0.5, -3.5, 1>, 1.1 open texture { White } }
cone { <2.5, -3, -1>, 0, <3.5, -3.5, 1.5>, 0.9 open texture { Purple } }
cylinder { <-5, -3, 0.5>, <5, 2, 3.5>, 0.3 open texture { Cyan } }
