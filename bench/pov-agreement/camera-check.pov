// Self-test of rayshade.inc: a plane through lookp, perpendicular
// to the view, coloured with the Rayshade screen coordinates of each point
// (red: sx, green: sy, as (s + 8)/(res + 16) so that they stay inside the
// colour map). Rendered to a 16-bit PPM, pixel (i, j) must read back
// sx = i and sy = j (j from the bottom) to a small fraction of a pixel;
// bench/pov-agreement.py --camera-check does that. The camera is oblique,
// with an up vector that is neither unit nor perpendicular to the view.
#version 3.7;
#include "rayshade.inc"

RayshadeCamera(<3, -9, 4>, <0.5, 1, -0.5>, <0.2, 0.3, 2>, 50, 0, 200, 150)

#declare Dn = RS_D / RS_L;
#declare Look = <0.5, 1, -0.5>;
// Screen coordinates of a point p of the plane through Look:
// sx = xres/2 + (p - Look).R / (W/xres), likewise sy with U and H.
// (Function bodies take floats only, hence the components.)
#declare Rx = RS_R.x; #declare Ry = RS_R.y; #declare Rz = RS_R.z;
#declare Ux = RS_U.x; #declare Uy = RS_U.y; #declare Uz = RS_U.z;
#declare Lx = Look.x; #declare Ly = Look.y; #declare Lz = Look.z;
#declare PxW = RS_W / RS_Xres; #declare PxH = RS_H / RS_Yres;
#declare Xr = RS_Xres; #declare Yr = RS_Yres;
#declare Sx = function(x, y, z) {
  (Xr / 2 + ((x - Lx) * Rx + (y - Ly) * Ry + (z - Lz) * Rz) / PxW + 8) / (Xr + 16) }
#declare Sy = function(x, y, z) {
  (Yr / 2 + ((x - Lx) * Ux + (y - Ly) * Uy + (z - Lz) * Uz) / PxH + 8) / (Yr + 16) }

plane {
  Dn, vdot(Look, Dn)
  texture {
    pigment {
      average
      pigment_map {
        [1 function { Sx(x, y, z) } color_map { [0 rgb 0] [1 rgb <1, 0, 0>] }]
        [1 function { Sy(x, y, z) } color_map { [0 rgb 0] [1 rgb <0, 1, 0>] }]
      }
    }
    // average halves each map; ambient 2 restores it.
    finish { ambient 2 diffuse 0 specular 0 }
  }
}
