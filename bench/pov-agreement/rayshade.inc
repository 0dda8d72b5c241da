// What every .pov file of this directory shares: Rayshade 4's pinhole
// camera (spec/rayshade.md 5.2) as a POV-Ray 3.7 perspective camera, flat
// colours, a black background.
//
// Rayshade: pixel column i (0 = left) and row j (0 = bottom) is the ray
//   D + (i - xres/2)(W/xres) R + (j - yres/2)(H/yres) U
// with D = lookp - eyep, L = |D|, R = normalise(D x up),
// U = normalise(R x D), W = 2L tan(hfov/2), H = 2L tan(vfov/2), and
// vfov = hfov yres/xres when not given (a ratio of angles, not tangents).
//
// POV-Ray 3.7 (tracepixel.cpp, perspective case) traces, for the same
// pixel, direction + ((i + 1/2)/xres - 1/2) right + ((j + 1/2)/yres - 1/2) up:
// pixel centres of a symmetric frustum. Taking right = W R and up = H U
// makes the two agree up to a constant half pixel, which goes into the
// direction vector: direction = D - (1/2)(W/xres) R - (1/2)(H/yres) U.
// (POV warns that the camera vectors are not perpendicular; that is this
// shift, and without look_at or angle it uses the vectors as given.)
//
// No mirroring is needed: POV only ever combines these vectors
// arithmetically, so with right = +R the image's left-to-right is R as in
// Rayshade, and its bottom-to-top is U. Handedness matters only for POV's
// look_at and its rotation keywords, which are not used for the camera.
//
// SampleShift (in pixels, normally 0) moves every ray by that much along
// both screen axes, for diagnosing a renderer that puts its one sample per
// pixel elsewhere (Rayshade's unjittered single sample sits at the lower
// left corner of the pixel, i - 1/2, spec 6.1). It can be set from the
// command line: Declare=RS_SampleShift=-0.5.
//
// The derived vectors are left declared (RS_*) for camera-check.pov.
#macro RayshadeCamera(Eye, Look, Up, Hfov, Vfov, Xres, Yres)
  #if (image_width != Xres | image_height != Yres)
    #error concat("render this scene at +W", str(Xres, 0, 0), " +H", str(Yres, 0, 0), "\n")
  #end
  #ifndef (RS_SampleShift) #declare RS_SampleShift = 0; #end
  #declare RS_D = Look - Eye;
  #declare RS_L = vlength(RS_D);
  #declare RS_R = vnormalize(vcross(RS_D, Up));
  #declare RS_U = vnormalize(vcross(RS_R, RS_D));
  #declare RS_Vfov = (Vfov > 0 ? Vfov : Hfov * Yres / Xres);
  #declare RS_W = 2 * RS_L * tan(radians(Hfov / 2));
  #declare RS_H = 2 * RS_L * tan(radians(RS_Vfov / 2));
  #declare RS_Xres = Xres;
  #declare RS_Yres = Yres;
  camera {
    perspective
    location Eye
    right RS_W * RS_R
    up RS_H * RS_U
    direction RS_D + (RS_SampleShift - 0.5) * (RS_W / Xres * RS_R + RS_H / Yres * RS_U)
  }
#end

// Flat colour: the pigment times ambient 1 times ambient_light 1, no
// diffuse or highlight, like a Rayshade surface with only `ambient` under
// `light 1 ambient`. Scenes declare their colours with it, in the order
// and under the names of the .ray file's surfaces, capitalised (`red` and
// `green` are POV-Ray keywords):
//   #declare Red = Flat(<1, 0, 0>)      texture { Red }
#macro Flat(C)
  texture { pigment { rgb C } finish { ambient 1 diffuse 0 specular 0 phong 0 } }
#end

global_settings { assumed_gamma 1.0 ambient_light 1 }
background { rgb 0 }
