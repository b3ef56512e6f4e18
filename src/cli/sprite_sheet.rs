//! Sprite sheets: frames trimmed to what they show, packed in order
//! ([`pack_in_rows`]), described in TexturePacker's JSON-hash format (read
//! by Phaser, PixiJS and many engines' importers) with Relief's own fields beside.

use crate::math::DVec2;
use crate::math::shelf_packing::pack_in_rows;
use image::RgbaImage;
use serde_json::{Value, json};

/// One rendered frame of the sheet.
pub struct SheetFrame {
    /// Its key in the JSON (`frame_0000`, …).
    pub name: String,
    /// The picture, straight alpha.
    pub colour: RgbaImage,
    /// Its normal map, same size.
    pub normals: RgbaImage,
    /// Its depth map, same size, if asked for.
    pub depth: Option<RgbaImage>,
    /// The model's origin in the untrimmed frame, pixels (y down).
    pub pivot: DVec2,
    /// Pitch, yaw and roll, degrees.
    pub pitch: f64,
    /// See `pitch`.
    pub yaw: f64,
    /// See `pitch`.
    pub roll: f64,
    /// Scene time, seconds.
    pub time: f64,
    /// The timeline's frame number, for a sheet of the timeline.
    pub timeline_frame: Option<u32>,
    /// The expression parameters it was posed at (`{name: value}`), when
    /// the scene has any.
    pub parameters: Option<serde_json::Value>,
}

/// A rectangle in pixels: left, top, width, height.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Rect {
    /// Left.
    pub x: u32,
    /// Top.
    pub y: u32,
    /// Width.
    pub w: u32,
    /// Height.
    pub h: u32,
}

/// The smallest rectangle holding every pixel with alpha > 0 in any of
/// `images` (all the same size); a frame that shows nothing keeps one
/// transparent pixel at its top-left corner.
pub fn trimmed_rect(images: &[&RgbaImage]) -> Rect {
    let (mut x0, mut y0, mut x1, mut y1) = (u32::MAX, u32::MAX, 0, 0);
    for image in images {
        for (x, y, p) in image.enumerate_pixels() {
            if p.0[3] > 0 {
                (x0, y0) = (x0.min(x), y0.min(y));
                (x1, y1) = (x1.max(x + 1), y1.max(y + 1));
            }
        }
    }
    if x0 == u32::MAX {
        return Rect {
            x: 0,
            y: 0,
            w: 1,
            h: 1,
        };
    }
    Rect {
        x: x0,
        y: y0,
        w: x1 - x0,
        h: y1 - y0,
    }
}

/// Names written into the sheet's `meta`.
pub struct SheetNames<'a> {
    /// The colour sheet's file name.
    pub image: &'a str,
    /// The normal sheet's file name.
    pub normal_map: &'a str,
    /// The depth sheet's file name, if there is one.
    pub depth_map: Option<&'a str>,
    /// The scene file it was made from.
    pub scene: &'a str,
    /// `up` or `down`: the normal map's green channel.
    pub normal_y: &'a str,
}

/// The packed sheets (colour and normals, one layout) and their description.
pub struct Sheet {
    /// Every frame's picture.
    pub colour: RgbaImage,
    /// Every frame's normal map, at the same place.
    pub normals: RgbaImage,
    /// Every frame's depth map, at the same place, if the frames have them.
    pub depth: Option<RgbaImage>,
    /// TexturePacker JSON-hash, with a `relief` object per frame and in `meta`.
    pub json: Value,
}

/// Trims `frames` (with `trim`; else keeps them whole), packs them with
/// `padding` pixels between and around, and describes the result. A frame's `pivot` is its model origin as a share
/// of the untrimmed frame (`sourceSize`), as TexturePacker gives pivots.
pub fn build_sheet(frames: &[SheetFrame], padding: u32, trim: bool, names: &SheetNames) -> Sheet {
    let trims = frame_rects(frames, trim);
    let sizes: Vec<(u32, u32)> = trims.iter().map(|t| (t.w, t.h)).collect();
    let packing = pack_in_rows(&sizes, padding);
    let (w, h) = packing.size;
    let mut colour = RgbaImage::new(w, h);
    let mut normals = RgbaImage::new(w, h);
    let mut depth = frames
        .iter()
        .all(|f| f.depth.is_some())
        .then(|| RgbaImage::new(w, h));
    let mut described = serde_json::Map::new();
    for ((frame, trim), &(x, y)) in frames.iter().zip(&trims).zip(&packing.positions) {
        copy_rect(&frame.colour, *trim, &mut colour, x, y);
        copy_rect(&frame.normals, *trim, &mut normals, x, y);
        if let (Some(sheet), Some(map)) = (depth.as_mut(), frame.depth.as_ref()) {
            copy_rect(map, *trim, sheet, x, y);
        }
        described.insert(frame.name.clone(), frame_json(frame, *trim, (x, y)));
    }
    let json = json!({
        "frames": described,
        "meta": meta_json(names, (w, h), padding),
    });
    Sheet {
        colour,
        normals,
        depth,
        json,
    }
}

/// The part of each frame that goes into the sheet: what it shows (with
/// `trim`), else the whole frame.
fn frame_rects(frames: &[SheetFrame], trim: bool) -> Vec<Rect> {
    frames
        .iter()
        .map(|f| {
            if trim {
                trimmed_rect(&[&f.colour, &f.normals])
            } else {
                Rect {
                    x: 0,
                    y: 0,
                    w: f.colour.width(),
                    h: f.colour.height(),
                }
            }
        })
        .collect()
}

/// A frame's TexturePacker entry: its `trim` of the source placed at
/// `at` in the sheet, its pivot, and Relief's pose of it.
fn frame_json(frame: &SheetFrame, trim: Rect, at: (u32, u32)) -> Value {
    let (x, y) = at;
    let (sw, sh) = frame.colour.dimensions();
    let mut relief = json!({
        "pitch": frame.pitch,
        "yaw": frame.yaw,
        "roll": frame.roll,
        "time": frame.time,
        "pivot_px": {"x": frame.pivot.x, "y": frame.pivot.y},
    });
    if let Some(n) = frame.timeline_frame {
        relief["timeline_frame"] = json!(n);
    }
    if let Some(parameters) = &frame.parameters {
        relief["parameters"] = parameters.clone();
    }
    json!({
        "frame": {"x": x, "y": y, "w": trim.w, "h": trim.h},
        "rotated": false,
        "trimmed": (trim.w, trim.h) != (sw, sh),
        "spriteSourceSize": {"x": trim.x, "y": trim.y, "w": trim.w, "h": trim.h},
        "sourceSize": {"w": sw, "h": sh},
        "pivot": {
            "x": frame.pivot.x / f64::from(sw),
            "y": frame.pivot.y / f64::from(sh),
        },
        "relief": relief,
    })
}

/// The sheet's `meta`: its image and `size`, and Relief's names of the
/// scene and the maps.
fn meta_json(names: &SheetNames, size: (u32, u32), padding: u32) -> Value {
    let (w, h) = size;
    json!({
        "app": "Relief",
        "version": env!("CARGO_PKG_VERSION"),
        "image": names.image,
        "format": "RGBA8888",
        "size": {"w": w, "h": h},
        "scale": "1",
        "relief": {
            "scene": names.scene,
            "normal_map": names.normal_map,
            "normal_y": names.normal_y,
            "depth_map": names.depth_map,
            "padding": padding,
        },
    })
}

/// Copies `rect` of `from` to (x, y) in `to`.
fn copy_rect(from: &RgbaImage, rect: Rect, to: &mut RgbaImage, x: u32, y: u32) {
    for dy in 0..rect.h {
        for dx in 0..rect.w {
            to.put_pixel(x + dx, y + dy, *from.get_pixel(rect.x + dx, rect.y + dy));
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use image::Rgba;

    fn frame(name: &str, dots: &[(u32, u32)]) -> SheetFrame {
        let mut colour = RgbaImage::new(20, 10);
        let mut normals = RgbaImage::new(20, 10);
        for &(x, y) in dots {
            colour.put_pixel(x, y, Rgba([200, 10, 10, 255]));
            normals.put_pixel(x, y, Rgba([128, 128, 255, 255]));
        }
        SheetFrame {
            name: name.into(),
            colour,
            normals,
            depth: None,
            pivot: DVec2::new(10.0, 5.0),
            pitch: 0.0,
            yaw: 45.0,
            roll: 0.0,
            time: 0.0,
            timeline_frame: None,
            parameters: None,
        }
    }

    #[test]
    fn the_trim_holds_every_visible_pixel_of_both_maps_and_no_more() {
        let mut a = RgbaImage::new(8, 8);
        let mut b = RgbaImage::new(8, 8);
        a.put_pixel(2, 3, Rgba([0, 0, 0, 1]));
        b.put_pixel(6, 5, Rgba([0, 0, 0, 9]));
        let rect = trimmed_rect(&[&a, &b]);
        assert_eq!(
            rect,
            Rect {
                x: 2,
                y: 3,
                w: 5,
                h: 3
            }
        );
        let empty = RgbaImage::new(8, 8);
        assert_eq!(
            trimmed_rect(&[&empty]),
            Rect {
                x: 0,
                y: 0,
                w: 1,
                h: 1
            }
        );
    }

    #[test]
    fn the_sheet_places_each_trimmed_frame_where_its_json_says() {
        let frames = [
            frame("frame_0000", &[(3, 2), (7, 6)]),
            frame("frame_0001", &[(15, 1)]),
        ];
        let names = SheetNames {
            image: "sheet.png",
            normal_map: "sheet_normals.png",
            depth_map: None,
            scene: "x.scene.ron",
            normal_y: "up",
        };
        let sheet = build_sheet(&frames, 1, true, &names);
        let meta = &sheet.json["meta"]["size"];
        assert_eq!(
            (meta["w"].as_u64(), meta["h"].as_u64()),
            (
                Some(u64::from(sheet.colour.width())),
                Some(u64::from(sheet.colour.height()))
            )
        );
        for f in &frames {
            let d = &sheet.json["frames"][&f.name];
            let at = |v: &Value, k: &str| v[k].as_u64().unwrap() as u32;
            let (fx, fy, w, h) = (
                at(&d["frame"], "x"),
                at(&d["frame"], "y"),
                at(&d["frame"], "w"),
                at(&d["frame"], "h"),
            );
            let (sx, sy) = (
                at(&d["spriteSourceSize"], "x"),
                at(&d["spriteSourceSize"], "y"),
            );
            for y in 0..h {
                for x in 0..w {
                    assert_eq!(
                        sheet.colour.get_pixel(fx + x, fy + y),
                        f.colour.get_pixel(sx + x, sy + y)
                    );
                    assert_eq!(
                        sheet.normals.get_pixel(fx + x, fy + y),
                        f.normals.get_pixel(sx + x, sy + y)
                    );
                }
            }
            assert_eq!(d["trimmed"], true);
            assert_eq!(d["pivot"]["x"], 0.5);
            assert_eq!(d["relief"]["yaw"], 45.0);
        }
        assert_eq!(sheet.json["frames"]["frame_0000"]["frame"]["w"], 5);
        assert_eq!(sheet.json["frames"]["frame_0001"]["frame"]["h"], 1);
        // Untrimmed: equal cells in a grid, each the whole frame.
        let grid = build_sheet(&frames, 1, false, &names);
        // Two 20 × 10 cells: W = max(20 + 2, ⌈√(2·21·11)⌉ + 1) = 23, so the
        // second goes below the first.
        assert_eq!(grid.json["frames"]["frame_0001"]["frame"]["x"], 1);
        assert_eq!(grid.json["frames"]["frame_0001"]["frame"]["y"], 12);
        assert_eq!(grid.json["frames"]["frame_0001"]["trimmed"], false);
        assert_eq!(
            grid.colour.get_pixel(1 + 15, 12 + 1),
            frames[1].colour.get_pixel(15, 1)
        );
    }
}
