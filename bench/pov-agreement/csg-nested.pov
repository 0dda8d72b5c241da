// POV-Ray side of csg-nested.ray (see there). Each Rayshade list of an
// open cylinder and two capping discs is a closed POV-Ray cylinder.
#version 3.7;
#include "rayshade.inc"
#include "transforms.inc"

RayshadeCamera(<0, -12, 5>, <0, 0, 0.5>, <0, 0, 1>, 50, 0, 200, 150)

#declare Red     = Flat(<1, 0, 0>)
#declare Green   = Flat(<0, 1, 0>)
#declare Blue    = Flat(<0, 0, 1>)
#declare Yellow  = Flat(<1, 1, 0>)
#declare Cyan    = Flat(<0, 1, 1>)
#declare Magenta = Flat(<1, 0, 1>)
#declare White   = Flat(<1, 1, 1>)
#declare Orange  = Flat(<1, 0.5, 0>)
#declare Purple  = Flat(<0.5, 0, 1>)
#declare Lime    = Flat(<0.5, 1, 0>)
#declare Pink    = Flat(<1, 0.5, 0.5>)
#declare Teal    = Flat(<0, 0.5, 0.5>)
#declare Grey    = Flat(<0.5, 0.5, 0.5>)

difference {
  difference {
    difference {
      intersection {
        sphere { 0, 1.4 texture { Red } }
        box { <-1, -1, -1>, <1, 1, 1> texture { Green } }
      }
      cylinder { <-1.6, 0, 0>, <1.6, 0, 0>, 0.55 texture { Blue } }
    }
    cylinder { <0, -1.6, 0>, <0, 1.6, 0>, 0.55 texture { Yellow } }
  }
  cylinder { <0, 0, -1.6>, <0, 0, 1.6>, 0.55 texture { Cyan } }
  Axis_Rotate_Trans(<1, 2, 0.5>, 35)
  scale 1.2
  translate <-3.3, 0, 1.3>
}

#declare Ring = torus { 1, 0.3 rotate x * 90 texture { Magenta } }

union {
  difference {
    box { <-1.2, -1.2, -0.35>, <1.2, 1.2, 0.35> texture { White }
      Axis_Rotate_Trans(<1, 1, 0>, 25) }
    object { Ring Axis_Rotate_Trans(x, 90) translate <0.3, 0, 0> }
  }
  sphere { 0, 1 texture { Orange }
    scale <0.9, 0.5, 0.4>
    Axis_Rotate_Trans(<0, 1, 1>, 40)
    translate <0.5, -0.6, 1.2>
  }
  translate <3.3, 0.5, 1.2>
}

#declare Lens = intersection {
  sphere { <0, 0, -0.8>, 1.2 }
  sphere { <0, 0, 0.8>, 1.2 }
}

object { Lens texture { Purple }
  Axis_Rotate_Trans(y, 70)
  translate <-1.2, -3, -0.6>
}
object { Lens texture { Lime }
  scale <1, 1, 0.8>
  Axis_Rotate_Trans(<1, -1, 1>, 50)
  translate <1, -3.5, -0.3>
}
difference {
  box { <-0.6, -0.6, -0.6>, <0.6, 0.6, 0.6> texture { Teal } }
  object { Lens texture { Pink }
    scale 0.6
    Axis_Rotate_Trans(x, 90)
    translate <0, -0.6, 0>
  }
  Axis_Rotate_Trans(z, 30)
  translate <0, -1, 2.7>
}
plane { <0, 0, 1>, -1.2 texture { Grey } }
