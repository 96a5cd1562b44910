//! The one drawing backend of the page: plotters on the canvas 2D context API, for
//! both `OffscreenCanvasRenderingContext2D` (in the worker, which owns the canvases)
//! and `CanvasRenderingContext2D` (the main-thread fallback). wasm-bindgen calls a
//! method by name, so one imported type serves both. Text is measured with the
//! context's `measureText`, never through plotters' font layer (which would add a
//! styled DOM element per label: refused by the page's CSP, and absent in a worker).
//! Each drawn text's box can be recorded, for the layout tests.

use plotters_backend::text_anchor::{HPos, VPos};
use plotters_backend::{
    BackendColor, BackendCoord, BackendStyle, BackendTextStyle, DrawingBackend, DrawingErrorKind, FontTransform,
};
use std::cell::RefCell;
use std::rc::Rc;

use serde::Serialize;
use wasm_bindgen::prelude::*;

#[wasm_bindgen]
extern "C" {
    /// A 2D context of a canvas or an offscreen canvas.
    #[wasm_bindgen(typescript_type = "CanvasRenderingContext2D | OffscreenCanvasRenderingContext2D")]
    pub type Context2d;
    #[wasm_bindgen(method, getter)]
    fn canvas(this: &Context2d) -> CanvasLike;
    #[wasm_bindgen(method, setter = fillStyle)]
    fn set_fill_style(this: &Context2d, style: &str);
    #[wasm_bindgen(method, setter = strokeStyle)]
    fn set_stroke_style(this: &Context2d, style: &str);
    #[wasm_bindgen(method, setter = lineWidth)]
    fn set_line_width(this: &Context2d, width: f64);
    #[wasm_bindgen(method, setter = font)]
    fn set_font(this: &Context2d, font: &str);
    #[wasm_bindgen(method, setter = textAlign)]
    fn set_text_align(this: &Context2d, align: &str);
    #[wasm_bindgen(method, setter = textBaseline)]
    fn set_text_baseline(this: &Context2d, baseline: &str);
    #[wasm_bindgen(method, js_name = beginPath)]
    fn begin_path(this: &Context2d);
    #[wasm_bindgen(method, js_name = closePath)]
    fn close_path(this: &Context2d);
    #[wasm_bindgen(method, js_name = moveTo)]
    fn move_to(this: &Context2d, x: f64, y: f64);
    #[wasm_bindgen(method, js_name = lineTo)]
    fn line_to(this: &Context2d, x: f64, y: f64);
    #[wasm_bindgen(method)]
    fn stroke(this: &Context2d);
    #[wasm_bindgen(method)]
    fn fill(this: &Context2d);
    #[wasm_bindgen(method, js_name = fillRect)]
    fn fill_rect(this: &Context2d, x: f64, y: f64, w: f64, h: f64);
    #[wasm_bindgen(method, js_name = strokeRect)]
    fn stroke_rect(this: &Context2d, x: f64, y: f64, w: f64, h: f64);
    #[wasm_bindgen(method)]
    fn arc(this: &Context2d, x: f64, y: f64, r: f64, start: f64, end: f64);
    #[wasm_bindgen(method, js_name = fillText)]
    fn fill_text(this: &Context2d, text: &str, x: f64, y: f64);
    #[wasm_bindgen(method, js_name = measureText)]
    fn measure_text(this: &Context2d, text: &str) -> Metrics;
    #[wasm_bindgen(method)]
    fn save(this: &Context2d);
    #[wasm_bindgen(method)]
    fn restore(this: &Context2d);
    #[wasm_bindgen(method)]
    fn translate(this: &Context2d, x: f64, y: f64);
    #[wasm_bindgen(method)]
    fn rotate(this: &Context2d, angle: f64);

    /// A canvas or an offscreen canvas: only its size is read.
    type CanvasLike;
    #[wasm_bindgen(method, getter)]
    fn width(this: &CanvasLike) -> u32;
    #[wasm_bindgen(method, getter)]
    fn height(this: &CanvasLike) -> u32;

    /// The `TextMetrics` of `measureText`.
    type Metrics;
    #[wasm_bindgen(method, getter)]
    fn width(this: &Metrics) -> f64;
}

/// A drawing error of the context (the context API reports none; kept for plotters).
#[derive(Debug)]
pub struct ContextError(String);

impl std::fmt::Display for ContextError {
    fn fmt(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
        write!(f, "canvas: {}", self.0)
    }
}

impl std::error::Error for ContextError {}

/// The box of one drawn text, px: [left, top, right, bottom] and the text.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct TextBox {
    /// [left, top, right, bottom], px.
    pub rect: [f64; 4],
    /// What was drawn.
    pub text: String,
}

/// plotters on a 2D context.
pub struct ContextBackend {
    context: Context2d,
    size: (u32, u32),
    /// The drawn texts' boxes, when recording.
    texts: Option<Rc<RefCell<Vec<TextBox>>>>,
}

type Result<T> = std::result::Result<T, DrawingErrorKind<ContextError>>;

fn css_color(color: BackendColor) -> String {
    let (r, g, b) = color.rgb;
    format!("rgba({r},{g},{b},{})", color.alpha)
}

fn font_of<S: BackendTextStyle>(style: &S) -> String {
    format!("{} {}px {}", style.style().as_str(), style.size(), style.family().as_str())
}

impl ContextBackend {
    /// The backend of a context; with `texts`, every drawn text's box goes there.
    pub fn new(context: Context2d, texts: Option<Rc<RefCell<Vec<TextBox>>>>) -> Self {
        let canvas = context.canvas();
        let size = (canvas.width(), canvas.height());
        ContextBackend { context, size, texts }
    }

    fn line_style<S: BackendStyle>(&self, style: &S) {
        self.context.set_stroke_style(&css_color(style.color()));
        self.context.set_line_width(style.stroke_width() as f64);
    }

    fn width_of(&self, text: &str) -> f64 {
        self.context.measure_text(text).width()
    }
}

/// Moves a horizontal or vertical line half a pixel, so that it is sharp.
fn crisp(from: BackendCoord, to: BackendCoord) -> ((f64, f64), (f64, f64)) {
    let (mut a, mut b) = ((from.0 as f64, from.1 as f64), (to.0 as f64, to.1 as f64));
    if a.0 == b.0 {
        a.0 -= 0.5;
        b.0 -= 0.5;
    }
    if a.1 == b.1 {
        a.1 -= 0.5;
        b.1 -= 0.5;
    }
    (a, b)
}

impl DrawingBackend for ContextBackend {
    type ErrorType = ContextError;

    fn get_size(&self) -> (u32, u32) {
        self.size
    }

    fn ensure_prepared(&mut self) -> Result<()> {
        Ok(())
    }

    fn present(&mut self) -> Result<()> {
        Ok(())
    }

    fn draw_pixel(&mut self, point: BackendCoord, color: BackendColor) -> Result<()> {
        if color.alpha > 0.0 {
            self.context.set_fill_style(&css_color(color));
            self.context.fill_rect(point.0 as f64, point.1 as f64, 1.0, 1.0);
        }
        Ok(())
    }

    fn draw_line<S: BackendStyle>(&mut self, from: BackendCoord, to: BackendCoord, style: &S) -> Result<()> {
        if style.color().alpha == 0.0 {
            return Ok(());
        }
        let (a, b) = crisp(from, to);
        self.line_style(style);
        self.context.begin_path();
        self.context.move_to(a.0, a.1);
        self.context.line_to(b.0, b.1);
        self.context.stroke();
        Ok(())
    }

    fn draw_rect<S: BackendStyle>(&mut self, ul: BackendCoord, br: BackendCoord, style: &S, fill: bool) -> Result<()> {
        if style.color().alpha == 0.0 {
            return Ok(());
        }
        let (x, y, w, h) = (ul.0 as f64, ul.1 as f64, (br.0 - ul.0) as f64, (br.1 - ul.1) as f64);
        if fill {
            self.context.set_fill_style(&css_color(style.color()));
            self.context.fill_rect(x, y, w, h);
        } else {
            self.line_style(style);
            self.context.stroke_rect(x, y, w, h);
        }
        Ok(())
    }

    fn draw_path<S: BackendStyle, I: IntoIterator<Item = BackendCoord>>(&mut self, path: I, style: &S) -> Result<()> {
        if style.color().alpha == 0.0 {
            return Ok(());
        }
        let mut path = path.into_iter();
        if let Some(start) = path.next() {
            self.line_style(style);
            self.context.begin_path();
            self.context.move_to(start.0 as f64, start.1 as f64);
            for p in path {
                self.context.line_to(p.0 as f64, p.1 as f64);
            }
            self.context.stroke();
        }
        Ok(())
    }

    fn fill_polygon<S: BackendStyle, I: IntoIterator<Item = BackendCoord>>(
        &mut self,
        path: I,
        style: &S,
    ) -> Result<()> {
        if style.color().alpha == 0.0 {
            return Ok(());
        }
        let mut path = path.into_iter();
        if let Some(start) = path.next() {
            self.context.set_fill_style(&css_color(style.color()));
            self.context.begin_path();
            self.context.move_to(start.0 as f64, start.1 as f64);
            for p in path {
                self.context.line_to(p.0 as f64, p.1 as f64);
            }
            self.context.close_path();
            self.context.fill();
        }
        Ok(())
    }

    fn draw_circle<S: BackendStyle>(&mut self, c: BackendCoord, radius: u32, style: &S, fill: bool) -> Result<()> {
        if style.color().alpha == 0.0 {
            return Ok(());
        }
        if fill {
            self.context.set_fill_style(&css_color(style.color()));
        } else {
            self.line_style(style);
        }
        self.context.begin_path();
        self.context.arc(c.0 as f64, c.1 as f64, radius as f64, 0.0, 2.0 * std::f64::consts::PI);
        if fill {
            self.context.fill();
        } else {
            self.context.stroke();
        }
        Ok(())
    }

    fn draw_text<S: BackendTextStyle>(&mut self, text: &str, style: &S, pos: BackendCoord) -> Result<()> {
        let color = style.color();
        if color.alpha == 0.0 || text.is_empty() {
            return Ok(());
        }
        let quarter_turns = match style.transform() {
            FontTransform::None => 0,
            FontTransform::Rotate90 => 1,
            FontTransform::Rotate180 => 2,
            FontTransform::Rotate270 => 3,
        };
        let (x, y) = (pos.0 as f64, pos.1 as f64);
        self.context.set_font(&font_of(style));
        let anchor = style.anchor();
        self.context.set_text_baseline(match anchor.v_pos {
            VPos::Top => "top",
            VPos::Center => "middle",
            VPos::Bottom => "bottom",
        });
        self.context.set_text_align(match anchor.h_pos {
            HPos::Left => "left",
            HPos::Right => "right",
            HPos::Center => "center",
        });
        self.context.set_fill_style(&css_color(color));
        if quarter_turns == 0 {
            self.context.fill_text(text, x, y);
        } else {
            self.context.save();
            self.context.translate(x, y);
            self.context.rotate(quarter_turns as f64 * std::f64::consts::FRAC_PI_2);
            self.context.fill_text(text, 0.0, 0.0);
            self.context.restore();
        }
        if self.texts.is_some() {
            let w = self.width_of(text);
            let h = style.size();
            let (ax, bx) = match anchor.h_pos {
                HPos::Left => (0.0, w),
                HPos::Center => (-0.5 * w, 0.5 * w),
                HPos::Right => (-w, 0.0),
            };
            let (ay, by) = match anchor.v_pos {
                VPos::Top => (0.0, h),
                VPos::Center => (-0.5 * h, 0.5 * h),
                VPos::Bottom => (-h, 0.0),
            };
            // The box's corners turned as the text is (a quarter turn maps (u, v) to (-v, u)).
            let corners = [(ax, ay), (bx, ay), (ax, by), (bx, by)].map(|(mut u, mut v)| {
                for _ in 0..quarter_turns {
                    (u, v) = (-v, u);
                }
                (x + u, y + v)
            });
            let xs = corners.map(|c| c.0);
            let ys = corners.map(|c| c.1);
            let rect = [
                xs.iter().copied().fold(f64::MAX, f64::min),
                ys.iter().copied().fold(f64::MAX, f64::min),
                xs.iter().copied().fold(f64::MIN, f64::max),
                ys.iter().copied().fold(f64::MIN, f64::max),
            ];
            if let Some(texts) = &self.texts {
                texts.borrow_mut().push(TextBox { rect, text: text.to_string() });
            }
        }
        Ok(())
    }

    /// Width from `measureText` in the font `draw_text` uses; height 1.2 em.
    fn estimate_text_size<S: BackendTextStyle>(&self, text: &str, style: &S) -> Result<(u32, u32)> {
        self.context.set_font(&font_of(style));
        let width = self.width_of(text);
        let width = if width.is_finite() { width } else { 0.6 * style.size() * text.len() as f64 };
        Ok((libm::ceil(width) as u32, libm::round(1.2 * style.size()) as u32))
    }
}
