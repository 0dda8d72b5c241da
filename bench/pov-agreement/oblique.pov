// POV-Ray side of oblique.ray (see there). Rayshade's rotate ax ay az deg
// (right-handed about the normalised axis) is Axis_Rotate_Trans(<ax, ay,
// az>, deg), which is built on vaxis_rotate and turns +x to +y about +z;
// Rayshade's transform is POV-Ray's matrix, row for row.
#version 3.7;
#include "rayshade.inc"
#include "transforms.inc"

RayshadeCamera(<1, -13, 3>, <0, 0, 0.5>, <0, 0, 1>, 50, 0, 200, 150)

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
#declare White   = Flat(<1, 1, 1>)

box { <-1, -0.5, -0.3>, <1, 0.5, 0.3> texture { Red }
  Axis_Rotate_Trans(<1, 2, 3>, 35)
  translate <-4.5, 0, 2.8>
}
cylinder { <0, 0, -1>, <0, 0, 1>, 0.4 open texture { Green }
  Axis_Rotate_Trans(<-1, 1, 0.5>, 60)
  translate <-2, 0, 2.8>
}
cone { <0, 0, -1>, 0.7, <0, 0, 1>, 0.1 open texture { Blue }
  scale <1, 0.5, 1>
  Axis_Rotate_Trans(<0.3, -1, 0.7>, 50)
  translate <0.5, 0, 2.5>
}
disc { <0, 0, 0>, <0, 0, 1>, 1 texture { Yellow }
  matrix <1, 0.4, 0, 0, 1, 0, 0.5, 0, 1, 0, 0, 0>
  Axis_Rotate_Trans(x, 70)
  translate <3, 0, 2.7>
}
torus { 0.9, 0.3 sturm texture { Cyan }
  rotate x * 90  // POV-Ray's torus axis y onto Rayshade's z
  scale <1, 1, 2.5>
  Axis_Rotate_Trans(<1, 0.2, 0>, 70)
  translate <5.3, 0, 1.8>
}
sphere { 0, 1 texture { Orange }
  matrix <1, 0, 0, 0.6, 1, 0, 0, 0, 0.5, 0, 0, 0>
  Axis_Rotate_Trans(<2, -1, 1>, 30)
  translate <-4.3, 0, -1.3>
}
box { <0, 0, 0>, <1, 1, 1> texture { Purple }
  matrix <1, 0.3, 0.2, -0.2, 0.8, 0.4, 0.1, -0.3, 1.2, -2.2, 0, -2.2>
}
polygon {
  5, <-0.8, -0.8, 0>, <0.8, -0.8, 0>, <0.8, 0.8, 0>, <-0.8, 0.8, 0>, <-0.8, -0.8, 0>
  texture { Lime }
  Axis_Rotate_Trans(<1, 0, 1>, 40)
  Axis_Rotate_Trans(<0, 1, 1>, -30)
  translate <0.8, 0, -1.2>
}
cylinder { <-0.9, 0, 0>, <0.9, 0, 0>, 0.5 open texture { Teal }
  scale <1, 1, 1.6>
  Axis_Rotate_Trans(<1, 1, 1>, -45)
  translate <3.2, 0, -1.6>
}
triangle { <0, 0, 0>, <1.5, 0, 0>, <0, 1.5, 0> texture { Magenta }
  Axis_Rotate_Trans(<0, 0, 2>, 200)
  Axis_Rotate_Trans(<1, -1, 0>, 60)
  translate <5.5, 0, -1.5>
}
box { <-3, -0.05, -0.05>, <3, 0.05, 0.05> texture { White }
  Axis_Rotate_Trans(z, 15)
  Axis_Rotate_Trans(x, -10)
  translate <0, 1, 0.7>
}
