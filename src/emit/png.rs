//! PNG renderings of the SVG figures, schematics and bond-graph drawings, in Rust (resvg), so
//! that no system tool or system font is needed.
//!
//! [`svg_to_png`] parses an SVG document, lays out its text with the fonts embedded in the
//! library (DejaVu Sans Book, Bold and Oblique, from `assets/fonts/`, under the Bitstream Vera
//! license in `assets/fonts/LICENSE`) and rasterizes it at `scale` device pixels per SVG user
//! unit (`scale = 2` gives a 1200 x 800 PNG of a 600 x 400 figure), on a white background.
//! Every font family resolves to DejaVu Sans: the named family `DejaVu Sans` that the plots and
//! drawings ask for first, and the generic families (`sans-serif`, `serif`) behind the other
//! names (`Helvetica`, `Arial`), which the embedded database does not hold. The text widths that
//! [`crate::plot::text_width`] measures for the layout are DejaVu Sans widths, so a PNG shows
//! the same layout the collision test checks. The result is the same on every machine.
//!
//! The rendering is behind the cargo feature `png` (on by default). Without it,
//! [`svg_to_png`] returns [`PngError::Disabled`], which names the feature.
//!
//! A rendering is bounded: a side of more than [`MAX_SIDE`] pixels is refused with
//! [`PngError::TooLarge`], so a hostile `width` cannot ask for unbounded memory.

use std::fmt;

/// The scale of the PNGs that `--png` writes: 2 pixels per SVG unit.
pub const DEFAULT_SCALE: f32 = 2.0;

/// The largest width or height of a rendering, in pixels.
pub const MAX_SIDE: u32 = 16_384;

/// Why an SVG could not be rendered.
#[derive(Debug, Clone, PartialEq)]
pub enum PngError {
    /// This build of cauer has no PNG rendering (built without the cargo feature `png`).
    Disabled,
    /// The scale is not a positive finite number.
    Scale {
        /// The scale asked for.
        scale: f32,
    },
    /// The SVG could not be parsed.
    Parse {
        /// The parser's message.
        reason: String,
    },
    /// The rendering would be larger than [`MAX_SIDE`] pixels on a side (or empty).
    TooLarge {
        /// Width in pixels.
        width: f64,
        /// Height in pixels.
        height: f64,
    },
    /// The pixels could not be encoded as PNG.
    Encode {
        /// The encoder's message.
        reason: String,
    },
}

impl fmt::Display for PngError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            PngError::Disabled => f.write_str(
                "this build of cauer cannot write PNG files: it was built without the cargo \
                 feature `png` (build it with `cargo build --release --features png`)",
            ),
            PngError::Scale { scale } => {
                write!(f, "the PNG scale {scale} is not a positive finite number")
            }
            PngError::Parse { reason } => write!(f, "the SVG could not be parsed: {reason}"),
            PngError::TooLarge { width, height } => write!(
                f,
                "a PNG of {width:.0} x {height:.0} pixels is outside 1 .. {MAX_SIDE} pixels a side"
            ),
            PngError::Encode { reason } => write!(f, "the PNG could not be encoded: {reason}"),
        }
    }
}

impl std::error::Error for PngError {}

/// Whether this build renders PNGs (the cargo feature `png`).
pub const ENABLED: bool = cfg!(feature = "png");

/// Renders an SVG document as a PNG file (its bytes) at `scale` pixels per SVG unit (see the
/// module docs).
///
/// ```
/// let svg = r#"<svg xmlns="http://www.w3.org/2000/svg" width="40" height="20"><rect x="5" y="5" width="10" height="10" fill="red"/></svg>"#;
/// match cauer::emit::png::svg_to_png(svg, 2.0) {
///     Ok(png) => assert_eq!(&png[1..4], b"PNG"),
///     Err(e) => assert_eq!(e, cauer::emit::png::PngError::Disabled),
/// }
/// ```
pub fn svg_to_png(svg: &str, scale: f32) -> Result<Vec<u8>, PngError> {
    if !(scale.is_finite() && scale > 0.0) {
        return Err(PngError::Scale { scale });
    }
    render(svg, scale)
}

#[cfg(not(feature = "png"))]
fn render(_svg: &str, _scale: f32) -> Result<Vec<u8>, PngError> {
    Err(PngError::Disabled)
}

#[cfg(feature = "png")]
fn render(svg: &str, scale: f32) -> Result<Vec<u8>, PngError> {
    use resvg::{tiny_skia, usvg};
    let options = usvg::Options {
        font_family: FAMILY.into(),
        ..usvg::Options::default()
    };
    let resolvers = usvg::Resolvers {
        font: fonts(),
        ..usvg::Resolvers::default()
    };
    let tree = usvg::Tree::from_str(svg, &options, &resolvers).map_err(|e| PngError::Parse {
        reason: e.to_string(),
    })?;
    let size = tree.size();
    let (width, height) = (
        (f64::from(size.width()) * f64::from(scale)).ceil(),
        (f64::from(size.height()) * f64::from(scale)).ceil(),
    );
    let side = 1.0..=f64::from(MAX_SIDE);
    if !(side.contains(&width) && side.contains(&height)) {
        return Err(PngError::TooLarge { width, height });
    }
    // Both sides are within 1 ..= MAX_SIDE, so the casts are exact.
    let mut pixmap = tiny_skia::Pixmap::new(width as u32, height as u32)
        .ok_or(PngError::TooLarge { width, height })?;
    pixmap.fill(tiny_skia::Color::WHITE);
    resvg::render(
        &tree,
        tiny_skia::Transform::from_scale(scale, scale),
        &mut pixmap.as_mut(),
    );
    pixmap.encode_png().map_err(|e| PngError::Encode {
        reason: e.to_string(),
    })
}

/// The family every text resolves to.
#[cfg(feature = "png")]
const FAMILY: &str = "DejaVu Sans";

/// The embedded fonts, loaded once into a font database shared by every rendering.
#[cfg(feature = "png")]
fn fonts() -> &'static resvg::usvg::FontdbResolver {
    use resvg::usvg::{fontdb, FontdbResolver};
    use std::sync::{Arc, OnceLock};
    static FACES: [&[u8]; 3] = [
        include_bytes!("../../assets/fonts/DejaVuSans.ttf"),
        include_bytes!("../../assets/fonts/DejaVuSans-Bold.ttf"),
        include_bytes!("../../assets/fonts/DejaVuSans-Oblique.ttf"),
    ];
    static RESOLVER: OnceLock<FontdbResolver> = OnceLock::new();
    RESOLVER.get_or_init(|| {
        FontdbResolver::new(|| {
            let mut db = fontdb::Database::new();
            for face in FACES {
                db.load_font_source(fontdb::Source::Binary(Arc::new(face)));
            }
            db.set_sans_serif_family(FAMILY);
            db.set_serif_family(FAMILY);
            db.set_monospace_family(FAMILY);
            db
        })
    })
}

#[cfg(all(test, feature = "png"))]
mod tests {
    use super::*;

    /// Decodes a PNG into its width, height and RGBA pixels.
    fn decode(png: &[u8]) -> (u32, u32, Vec<u8>) {
        let p = resvg::tiny_skia::Pixmap::decode_png(png).expect("a PNG");
        (p.width(), p.height(), p.data().to_vec())
    }

    #[test]
    fn text_renders_with_the_embedded_font() {
        let with_text = r#"<svg xmlns="http://www.w3.org/2000/svg" width="80" height="30" font-family="Helvetica, sans-serif"><text x="5" y="20" font-size="14">Za 1e3</text></svg>"#;
        let blank = r#"<svg xmlns="http://www.w3.org/2000/svg" width="80" height="30"></svg>"#;
        let (w, h, text_pixels) = decode(&svg_to_png(with_text, 2.0).unwrap());
        assert_eq!((w, h), (160, 60));
        let (_, _, blank_pixels) = decode(&svg_to_png(blank, 2.0).unwrap());
        assert!(
            blank_pixels.iter().all(|&b| b == 255),
            "a blank page is white"
        );
        let dark = text_pixels.chunks(4).filter(|p| p[0] < 128).count();
        assert!(dark > 100, "the text drew {dark} dark pixels");
    }

    #[test]
    fn bad_input_is_a_named_error() {
        assert!(matches!(
            svg_to_png("<svg", 1.0),
            Err(PngError::Parse { .. })
        ));
        assert!(matches!(
            svg_to_png("<svg/>", f32::NAN),
            Err(PngError::Scale { .. })
        ));
        let huge = r#"<svg xmlns="http://www.w3.org/2000/svg" width="100000" height="10"/>"#;
        assert!(matches!(
            svg_to_png(huge, 1.0),
            Err(PngError::TooLarge { .. })
        ));
    }
}
