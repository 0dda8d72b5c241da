// POV-Ray side of tori.ray (see there). POV-Ray's torus { major, minor }
// is centred at the origin around the y axis; Reorient_Trans(y, axis)
// turns it onto Rayshade's axis before it is moved to the centre. `sturm`
// asks for POV-Ray's more careful quartic root finder.
#version 3.7;
#include "rayshade.inc"
#include "transforms.inc"

RayshadeCamera(<-2, -13, 6>, <0, 0, 0.5>, <0, 0, 1>, 45, 0, 200, 150)

#declare Red     = Flat(<1, 0, 0>)
#declare Green   = Flat(<0, 1, 0>)
#declare Blue    = Flat(<0, 0, 1>)
#declare Yellow  = Flat(<1, 1, 0>)
#declare Magenta = Flat(<1, 0, 1>)
#declare Cyan    = Flat(<0, 1, 1>)

#macro Torus(R, Rt, Centre, Axis)
  torus { R, Rt sturm Reorient_Trans(y, Axis) translate Centre
#end

Torus(2, 0.5, <0, 0, 0>, <0, 0, 1>) texture { Red } }
Torus(1, 0.3, <3.2, 1, 2>, <1, -1, 1>) texture { Green } }
Torus(1, 0.4, <0, 0, 0>, <0, 0, 1>) texture { Blue }
  scale <1.5, 1, 0.5>
  Axis_Rotate_Trans(x, 60)
  translate <-3.5, 1, 2.5>
}
Torus(0.8, 0.35, <0, -2, 2.5>, <1, 0, 0>) texture { Yellow } }
Torus(0.7, 0.25, <3.5, -2.5, -0.5>, <0.15, -1, 0.45>) texture { Magenta } }
Torus(1.2, 0.2, <-4, -2, -0.3>, <1, -0.1, 0.02>) texture { Cyan } }
