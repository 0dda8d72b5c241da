// POV-Ray side of instances.ray (see there). POV-Ray, too, applies
// transformations in the order written, and an object's texture to those
// of its parts that have none.
#version 3.7;
#include "rayshade.inc"
#include "transforms.inc"

RayshadeCamera(<0, -14, 1.5>, <0, 0, 0.5>, <0, 0, 1>, 55, 0, 200, 150)

#declare White   = Flat(<1, 1, 1>)
#declare Red     = Flat(<1, 0, 0>)
#declare Green   = Flat(<0, 1, 0>)
#declare Blue    = Flat(<0, 0, 1>)
#declare Yellow  = Flat(<1, 1, 0>)
#declare Cyan    = Flat(<0, 1, 1>)
#declare Magenta = Flat(<1, 0, 1>)
#declare Orange  = Flat(<1, 0.5, 0>)
#declare Purple  = Flat(<0.5, 0, 1>)
#declare Lime    = Flat(<0.5, 1, 0>)
#declare Teal    = Flat(<0, 0.5, 0.5>)
#declare Pink    = Flat(<1, 0.5, 0.5>)
#declare Grey    = Flat(<0.5, 0.5, 0.5>)
#declare Navy    = Flat(<0, 0, 0.5>)

#declare Arrow = union {
  box { <-1, -0.15, -0.15>, <0.3, 0.15, 0.15> }
  cone { <0.4, 0, 0>, 0.4, <1.2, 0, 0>, 0 open }
  disc { <0.4, 0, 0>, <-1, 0, 0>, 0.4 texture { White } }
}

object { Arrow texture { Red } translate <-5.5, 0, 3.5> }
object { Arrow texture { Green } Axis_Rotate_Trans(y, -90) translate <-3, 0, 1.9> }
object { Arrow texture { Blue } translate <2, 0, 0> Axis_Rotate_Trans(y, -90) translate <-1.5, 0, 1.3> }
object { Arrow texture { Yellow } scale <1.5, 1, 0.5> Axis_Rotate_Trans(<1, 1, 1>, 40) translate <1.5, 0, 3.5> }
// Rayshade's transform a b c d e f g h i tx ty tz maps (x, y, z) to
// x(a, b, c) + y(d, e, f) + z(g, h, i) + t, as POV-Ray's matrix does.
object { Arrow texture { Cyan } matrix <1, 0, 0.5, 0, 1, 0, 0.3, 0, 1, 4.5, 0, 3> }
object { Arrow texture { Magenta } Axis_Rotate_Trans(y, 30) scale <1, 1, 2> translate <-5, 0, 0> }
object { Arrow texture { Orange } scale <1, 1, 2> Axis_Rotate_Trans(y, 30) translate <-2.5, 0, 0> }

#declare Tilted = sphere { 0, 1 scale <0.6, 0.6, 0.3> Axis_Rotate_Trans(y, 45) }
object { Tilted texture { Purple } scale <1.5, 1, 1> translate <0, 0, 0.3> }

#declare Pair = union {
  object { Arrow translate <0, 0, 0.5> }
  object { Arrow Axis_Rotate_Trans(x, 180) translate <0, 0, -0.5> }
}
object { Pair texture { Lime } Axis_Rotate_Trans(y, 20) translate <3, 0, 0.3> }

object { Arrow texture { Teal } scale <-1, 1, 1> translate <-4.5, 0, -2.5> }
union {
  box { <-0.5, -0.5, -0.5>, <0.5, 0.5, 0.5> texture { Pink } Axis_Rotate_Trans(z, 45) }
  sphere { <0, 0, 0.8>, 0.5 texture { Pink } }
  Axis_Rotate_Trans(x, -20)
  translate <-1.5, 0, -2.8>
}
object { Arrow texture { Grey } matrix <0.8, 0, 0.6, 0.2, 1, 0, -0.6, 0.3, 0.8, 1.5, 0, -2.5> }
object { Arrow texture { Navy } Axis_Rotate_Trans(<1, 2, 3>, 70) translate <4.5, 0, -2.5> }
