// POV-Ray side of csg-solids.ray (see there).
#version 3.7;
#include "rayshade.inc"
#include "transforms.inc"

RayshadeCamera(<2, -12, 5>, <0, 0, 0.5>, <0, 0, 1>, 50, 0, 200, 150)

#declare Red     = Flat(<1, 0, 0>)
#declare Green   = Flat(<0, 1, 0>)
#declare Blue    = Flat(<0, 0, 1>)
#declare Yellow  = Flat(<1, 1, 0>)
#declare White   = Flat(<1, 1, 1>)
#declare Cyan    = Flat(<0, 1, 1>)
#declare Magenta = Flat(<1, 0, 1>)
#declare Orange  = Flat(<1, 0.5, 0>)
#declare Purple  = Flat(<0.5, 0, 1>)
#declare Lime    = Flat(<0.5, 1, 0>)
#declare Teal    = Flat(<0, 0.5, 0.5>)
#declare Pink    = Flat(<1, 0.5, 0.5>)
#declare Grey    = Flat(<0.5, 0.5, 0.5>)
#declare Navy    = Flat(<0, 0, 0.5>)

// The half-space behind Rayshade's triangle P1 P2 P3, whose outward normal
// is (P2 - P1) x (P3 - P2).
#macro Face(P1, P2, P3, T)
  #local N = vnormalize(vcross(P2 - P1, P3 - P2));
  plane { N, vdot(N, P1) texture { T } }
#end

#declare Tetra = intersection {
  Face(<1, -1, -1>, <-1, -1, 1>, <-1, 1, -1>, Red)
  Face(<1, 1, 1>, <-1, 1, -1>, <-1, -1, 1>, Green)
  Face(<1, 1, 1>, <-1, -1, 1>, <1, -1, -1>, Blue)
  Face(<1, 1, 1>, <1, -1, -1>, <-1, 1, -1>, Yellow)
}

difference {
  box { <-1, -1, -1>, <1, 1, 1> texture { White } }
  object { Tetra scale 1.3 }
  Axis_Rotate_Trans(z, 20)
  translate <-4, 0, 2.2>
}
intersection {
  sphere { 0, 1.35 texture { Cyan } }
  object { Tetra scale <-1.25, 1.25, 1.25> }
  Axis_Rotate_Trans(x, 15)
  translate <-0.5, 0, 2.2>
}

#declare Cut = difference {
  box { <-1, -1, -1>, <1, 1, 1> }
  object { Tetra scale 1.3 Axis_Rotate_Trans(z, 45) }
}
object { Cut texture { Magenta }
  scale <1, -1, 1>
  Axis_Rotate_Trans(<1, 1, 0>, 30)
  translate <3.5, 0, 2.2>
}

intersection {
  sphere { 0, 1 texture { Orange } scale <1.6, 0.8, 0.8> }
  cylinder { <0, 0, -1.2>, <0, 0, 1.2>, 0.45 texture { Purple }
    scale <1, 2, 1>
    Axis_Rotate_Trans(<1, 1, 0>, 40)
  }
  translate <-3.5, -2, -0.8>
}
difference {
  torus { 1, 0.4 sturm rotate x * 90 texture { Lime } }
  box { <-1.6, -1.6, 0>, <1.6, 0.4, 0.6> texture { Teal } }
  matrix <-1, 0, 0, 0.3, 1, 0, 0, 0.2, 1, 0.3, -2.5, -0.6>
}
difference {
  union {
    sphere { <-0.4, 0, 0>, 0.9 texture { Pink } }
    sphere { 0, 1 texture { Grey } scale <0.6, 0.6, 1.3> translate <0.6, 0, 0> }
  }
  box { <-0.5, -0.5, -0.5>, <0.5, 0.5, 0.5> texture { Navy }
    Axis_Rotate_Trans(<1, -1, 1>, 30)
    translate <0, -0.8, 0.5>
  }
  translate <3.8, -2.2, -0.5>
}
