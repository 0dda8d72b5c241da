//! OpenEXR through the `exr` crate: written as 32-bit float R, G, B
//! channels (or one Y channel for grey), losslessly ZIP-compressed, the
//! linear values unclamped; read from the first layer's R, G, B (or Y)
//! channels of any sample type. The header is read and its size checked
//! before the pixels are decoded.

use std::io::Cursor;
use std::path::Path;

use ::exr::prelude::{
    read, AnyChannel, AnyChannels, Encoding, FlatSamples, Image as ExrImage, Layer,
    LayerAttributes, ReadChannels, ReadLayers, SmallVec, WritableImage,
};

use super::image::{check_size, image_error};
use crate::render::{Channels, Image};
use crate::{Error, Result};

pub fn encode(image: &Image, channels: Channels) -> Result<Vec<u8>> {
    let size = (image.width as usize, image.height as usize);
    let plane = |f: fn(&crate::Color) -> f32| image.pixels.iter().map(f).collect::<Vec<f32>>();
    let list: SmallVec<[AnyChannel<FlatSamples>; 4]> = match channels {
        Channels::Grey => SmallVec::from_vec(vec![AnyChannel::new(
            "Y",
            FlatSamples::F32(image.samples(Channels::Grey)),
        )]),
        Channels::Rgb => SmallVec::from_vec(vec![
            AnyChannel::new("R", FlatSamples::F32(plane(|c| c.x))),
            AnyChannel::new("G", FlatSamples::F32(plane(|c| c.y))),
            AnyChannel::new("B", FlatSamples::F32(plane(|c| c.z))),
        ]),
    };
    let layer = Layer::new(
        size,
        LayerAttributes::default(),
        Encoding::SMALL_LOSSLESS,
        AnyChannels::sort(list),
    );
    let mut out = Cursor::new(Vec::new());
    ExrImage::from_layer(layer)
        .write()
        .to_buffered(&mut out)
        .map_err(|e| Error::Invalid(format!("OpenEXR encoding failed: {e}")))?;
    Ok(out.into_inner())
}

pub fn decode(bytes: &[u8], name: &Path) -> Result<Image> {
    let bad =
        |e: ::exr::error::Error| image_error(name, format!("not a readable OpenEXR file: {e}"));
    let meta = ::exr::meta::MetaData::read_from_buffered(Cursor::new(bytes), false).map_err(bad)?;
    let Some(first) = meta.headers.first() else {
        return Err(image_error(name, "the OpenEXR file has no layer"));
    };
    let size = first.layer_size;
    let side = |v: usize| u32::try_from(v).unwrap_or(u32::MAX);
    let (width, height) = (side(size.0), side(size.1));
    check_size(name, width, height)?;
    let image = read()
        .no_deep_data()
        .largest_resolution_level()
        .all_channels()
        .first_valid_layer()
        .all_attributes()
        .from_buffered(Cursor::new(bytes))
        .map_err(bad)?;
    let layer = &image.layer_data;
    let (w, h) = (layer.size.0, layer.size.1);
    if (w, h) != (size.0, size.1) {
        return Err(image_error(
            name,
            "the layer read is not the layer of the header",
        ));
    }
    let find = |wanted: &str| {
        layer
            .channel_data
            .list
            .iter()
            .find(|c| c.name == *wanted)
            .map(|c| c.sample_data.values_as_f32().collect::<Vec<f32>>())
    };
    let n = w * h;
    let (channels, samples) =
        match (find("R"), find("G"), find("B"), find("Y")) {
            (Some(r), Some(g), Some(b), _) if r.len() == n && g.len() == n && b.len() == n => {
                let mut s = Vec::with_capacity(3 * n);
                for i in 0..n {
                    s.extend([r[i], g[i], b[i]]);
                }
                (Channels::Rgb, s)
            }
            (_, _, _, Some(y)) if y.len() == n => (Channels::Grey, y),
            _ => return Err(image_error(
                name,
                "the OpenEXR file's first layer has neither R, G and B channels nor a Y channel",
            )),
        };
    Image::from_samples(width, height, channels, &samples)
        .ok_or_else(|| image_error(name, "the decoded samples do not fill the image"))
}
