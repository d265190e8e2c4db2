//! DXF import: closed `LWPOLYLINE` and 2D `POLYLINE` entities become the
//! rings of a region.
//!
//! - Vertex coordinates are taken as their exact f64 values.
//! - Bulges (circular arcs between vertices) are flattened into chords: each
//!   arc gets the fewest segments whose sagitta (the largest distance between
//!   chord and arc) is at most the **chord tolerance**, and at least one
//!   segment per 90° of arc. The tolerance is [`DxfOptions::chord_tolerance`]
//!   (default [`DEFAULT_CHORD_TOLERANCE`] = 0.01 drawing units) and is
//!   recorded in [`DxfImport::chord_tolerance`]. Inserted points lie on the
//!   arc up to f64 rounding, so the flattened ring is inscribed in the arc.
//! - The closed loop with the largest exact area is the outline; every other
//!   loop must start inside it and becomes a hole (validation then checks
//!   that holes are strictly inside and disjoint). A loop outside the
//!   outline is an error: the drawing holds more than one part.
//! - An open polyline is an error, except that a polyline whose last vertex
//!   equals its first is taken as closed.
//! - `$INSUNITS` from the header gives the units (`"mm"`, `"in"`, …); unitless
//!   drawings have none.
//! - Extrusion direction must be +z or −z (−z mirrors x, as the DXF
//!   arbitrary-axis rule says). Entities in paper space, 3D polylines,
//!   meshes and all other entity types are ignored and counted.

use std::fmt;
use std::io::Cursor;

use dxf::Drawing;
use dxf::entities::{Entity, EntityType};
use dxf::enums::Units;

use crate::exact::Rational;
use crate::geom::{MAX_VERTICES, QPoint, QRegion, RingLocation, point_in_ring, twice_signed_area};

/// Default chord tolerance for flattening arcs, in drawing units.
pub const DEFAULT_CHORD_TOLERANCE: f64 = 0.01;

/// Most chord segments one arc may be flattened into.
pub const MAX_SEGMENTS_PER_ARC: usize = 4096;

/// Import options.
#[derive(Clone, Debug, PartialEq)]
pub struct DxfOptions {
    /// Largest allowed distance between an arc and its chords (drawing
    /// units, finite and positive).
    pub chord_tolerance: f64,
}

impl Default for DxfOptions {
    fn default() -> Self {
        DxfOptions {
            chord_tolerance: DEFAULT_CHORD_TOLERANCE,
        }
    }
}

/// Which DXF entity a loop came from.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct EntityRef {
    /// Position among the drawing's entities (from 0).
    pub index: usize,
    /// `"LWPOLYLINE"` or `"POLYLINE"`.
    pub kind: &'static str,
    /// The entity handle, hexadecimal as in the file.
    pub handle: String,
}

impl fmt::Display for EntityRef {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "entity #{} ({}, handle {})",
            self.index, self.kind, self.handle
        )
    }
}

/// The result of an import: an unvalidated region and what was done.
#[derive(Clone, Debug, PartialEq)]
pub struct DxfImport {
    /// Outline and holes (holes in entity order), not yet validated.
    pub region: QRegion,
    /// Units from `$INSUNITS`, if any.
    pub units: Option<String>,
    /// The chord tolerance used for arcs.
    pub chord_tolerance: f64,
    /// The entity of the outline.
    pub outline_entity: EntityRef,
    /// The entity of each hole, in hole order.
    pub hole_entities: Vec<EntityRef>,
    /// Arcs (nonzero bulges) flattened.
    pub arcs_flattened: usize,
    /// Entities ignored (other types, paper space, 3D polylines, meshes).
    pub ignored_entities: usize,
}

/// Why a DXF drawing cannot be imported.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum DxfImportError {
    /// The DXF reader rejected the file.
    #[error("malformed DXF: {0}; export the drawing again as ASCII or binary DXF")]
    Read(String),
    /// The chord tolerance is not finite and positive.
    #[error("chord tolerance {0} must be finite and positive")]
    BadTolerance(f64),
    /// An open polyline.
    #[error(
        "{entity} is an open polyline ({vertices} vertices); part outlines and holes must be closed polylines: close it in CAD"
    )]
    OpenPolyline {
        /// The entity.
        entity: EntityRef,
        /// Its vertex count.
        vertices: usize,
    },
    /// No closed polyline at all.
    #[error(
        "no closed LWPOLYLINE or POLYLINE found ({ignored} other entities ignored); draw the part outline as a closed polyline"
    )]
    NoClosedLoop {
        /// Entities ignored.
        ignored: usize,
    },
    /// A vertex or bulge that is NaN or infinite.
    #[error("{entity} vertex {vertex}: a coordinate or bulge is not finite; fix the drawing")]
    NotFinite {
        /// The entity.
        entity: EntityRef,
        /// Vertex index within the entity.
        vertex: usize,
    },
    /// An arc that needs too many segments at this tolerance.
    #[error(
        "{entity} vertex {vertex}: the arc needs more than {limit} chords at chord tolerance {tolerance}; use a larger tolerance"
    )]
    TooManySegments {
        /// The entity.
        entity: EntityRef,
        /// Vertex index (start of the arc).
        vertex: usize,
        /// The tolerance.
        tolerance: f64,
        /// The limit ([`MAX_SEGMENTS_PER_ARC`]).
        limit: usize,
    },
    /// More flattened vertices than the region limit.
    #[error(
        "the drawing flattens to more than {limit} vertices; simplify it or use a larger chord tolerance"
    )]
    TooManyVertices {
        /// The limit ([`MAX_VERTICES`]).
        limit: usize,
    },
    /// An entity not in the xy plane.
    #[error(
        "{entity} has extrusion direction ({x}, {y}, {z}); only entities in the xy plane (extrusion ±z) are supported"
    )]
    UnsupportedExtrusion {
        /// The entity.
        entity: EntityRef,
        /// Extrusion x.
        x: f64,
        /// Extrusion y.
        y: f64,
        /// Extrusion z.
        z: f64,
    },
    /// A loop outside the outline.
    #[error(
        "{entity} lies outside the outline ({outline}); a part file holds one part: remove it or put it in its own file"
    )]
    LoopOutsideOutline {
        /// The stray loop.
        entity: EntityRef,
        /// The outline's entity.
        outline: EntityRef,
    },
}

/// A polyline vertex in OCS.
struct Vtx {
    x: f64,
    y: f64,
    bulge: f64,
}

/// Import a DXF drawing (ASCII or binary) from bytes.
pub fn import_dxf(bytes: &[u8], options: &DxfOptions) -> Result<DxfImport, DxfImportError> {
    let tol = options.chord_tolerance;
    if !(tol.is_finite() && tol > 0.0) {
        return Err(DxfImportError::BadTolerance(tol));
    }
    // The reader is third-party code; a panic inside it must not escape.
    let loaded = std::panic::catch_unwind(|| {
        let mut cursor = Cursor::new(bytes);
        Drawing::load(&mut cursor)
    });
    let drawing = match loaded {
        Ok(Ok(d)) => d,
        Ok(Err(e)) => return Err(DxfImportError::Read(e.to_string())),
        Err(_) => {
            return Err(DxfImportError::Read(
                "the DXF reader failed on this input".to_string(),
            ));
        }
    };
    let units = units_name(drawing.header.default_drawing_units);

    let mut loops: Vec<(EntityRef, Vec<QPoint>)> = Vec::new();
    let mut ignored = 0usize;
    let mut arcs = 0usize;
    let mut total = 0usize;
    for (index, ent) in drawing.entities().enumerate() {
        let Some(RawPolyline {
            kind,
            verts,
            closed,
            extrusion: ext,
        }) = polyline_of(ent)
        else {
            ignored += 1;
            continue;
        };
        let entity = EntityRef {
            index,
            kind,
            handle: format!("{:X}", ent.common.handle.0),
        };
        let mirror = if ext.0.abs() < 1e-12 && ext.1.abs() < 1e-12 && ext.2 > 0.0 {
            false
        } else if ext.0.abs() < 1e-12 && ext.1.abs() < 1e-12 && ext.2 < 0.0 {
            true
        } else {
            return Err(DxfImportError::UnsupportedExtrusion {
                entity,
                x: ext.0,
                y: ext.1,
                z: ext.2,
            });
        };
        let mut verts = verts;
        for (k, v) in verts.iter().enumerate() {
            if !(v.x.is_finite() && v.y.is_finite() && v.bulge.is_finite()) {
                return Err(DxfImportError::NotFinite { entity, vertex: k });
            }
        }
        let closed = closed
            || (verts.len() >= 4
                && verts.first().map(|v| (v.x, v.y)) == verts.last().map(|v| (v.x, v.y)));
        if !closed {
            return Err(DxfImportError::OpenPolyline {
                entity,
                vertices: verts.len(),
            });
        }
        if verts.len() >= 2 && verts.first().map(|v| (v.x, v.y)) == verts.last().map(|v| (v.x, v.y))
        {
            verts.pop();
        }
        let flat = flatten(&verts, tol, &entity, &mut arcs, &mut total)?;
        let mut ring = Vec::with_capacity(flat.len());
        for (x, y) in flat {
            let x = if mirror { -x } else { x };
            match QPoint::from_f64(x, y) {
                Some(p) => ring.push(p),
                None => {
                    return Err(DxfImportError::NotFinite {
                        entity,
                        vertex: ring.len(),
                    });
                }
            }
        }
        loops.push((entity, ring));
    }
    if loops.is_empty() {
        return Err(DxfImportError::NoClosedLoop { ignored });
    }
    let mut best = 0;
    let mut best_area = Rational::ZERO;
    for (i, (_, ring)) in loops.iter().enumerate() {
        let a = twice_signed_area(ring).abs();
        if a > best_area {
            best = i;
            best_area = a;
        }
    }
    let (outline_entity, outline) = loops.remove(best);
    let mut holes = Vec::new();
    let mut hole_entities = Vec::new();
    for (entity, ring) in loops {
        let inside = ring
            .first()
            .map(|p| point_in_ring(p, &outline))
            .unwrap_or(RingLocation::Inside);
        if inside == RingLocation::Outside {
            return Err(DxfImportError::LoopOutsideOutline {
                entity,
                outline: outline_entity,
            });
        }
        holes.push(ring);
        hole_entities.push(entity);
    }
    Ok(DxfImport {
        region: QRegion { outline, holes },
        units,
        chord_tolerance: tol,
        outline_entity,
        hole_entities,
        arcs_flattened: arcs,
        ignored_entities: ignored,
    })
}

/// A usable polyline: kind, OCS vertices, closed flag and extrusion.
struct RawPolyline {
    kind: &'static str,
    verts: Vec<Vtx>,
    closed: bool,
    extrusion: (f64, f64, f64),
}

fn polyline_of(ent: &Entity) -> Option<RawPolyline> {
    if ent.common.is_in_paper_space {
        return None;
    }
    match &ent.specific {
        EntityType::LwPolyline(p) => {
            let verts = p
                .vertices
                .iter()
                .map(|v| Vtx {
                    x: v.x,
                    y: v.y,
                    bulge: v.bulge,
                })
                .collect();
            let e = &p.extrusion_direction;
            Some(RawPolyline {
                kind: "LWPOLYLINE",
                verts,
                closed: p.is_closed(),
                extrusion: (e.x, e.y, e.z),
            })
        }
        EntityType::Polyline(p) => {
            if p.is_3d_polyline() || p.is_3d_polygon_mesh() || p.is_polyface_mesh() {
                return None;
            }
            let verts = p
                .vertices()
                .filter(|v| !v.is_spline_frame_control_point())
                .map(|v| Vtx {
                    x: v.location.x,
                    y: v.location.y,
                    bulge: v.bulge,
                })
                .collect();
            let e = &p.normal;
            Some(RawPolyline {
                kind: "POLYLINE",
                verts,
                closed: p.is_closed(),
                extrusion: (e.x, e.y, e.z),
            })
        }
        _ => None,
    }
}

/// Flatten a closed polyline's bulges into points (f64, OCS).
fn flatten(
    verts: &[Vtx],
    tol: f64,
    entity: &EntityRef,
    arcs: &mut usize,
    total: &mut usize,
) -> Result<Vec<(f64, f64)>, DxfImportError> {
    let n = verts.len();
    let mut out = Vec::with_capacity(n);
    for (i, v) in verts.iter().enumerate() {
        out.push((v.x, v.y));
        let w = &verts[(i + 1) % n];
        let (dx, dy) = (w.x - v.x, w.y - v.y);
        let chord = dx.hypot(dy);
        if v.bulge != 0.0 && chord > 0.0 && n >= 2 {
            *arcs += 1;
            let b = v.bulge;
            let theta = 4.0 * b.atan(); // signed included angle
            let radius = chord * (1.0 + b * b) / (4.0 * b.abs());
            // Largest half-angle per chord with sagitta ≤ tol.
            let half = if tol >= 2.0 * radius {
                std::f64::consts::PI
            } else {
                (1.0 - tol / radius).clamp(-1.0, 1.0).acos()
            };
            let by_tol = theta.abs() / (2.0 * half);
            let by_quarter = theta.abs() / std::f64::consts::FRAC_PI_2;
            let needed = by_tol.max(by_quarter).ceil().max(1.0);
            if !needed.is_finite() || needed > MAX_SEGMENTS_PER_ARC as f64 {
                return Err(DxfImportError::TooManySegments {
                    entity: entity.clone(),
                    vertex: i,
                    tolerance: tol,
                    limit: MAX_SEGMENTS_PER_ARC,
                });
            }
            let segs = needed as usize;
            // Center: chord midpoint + left normal · (chord/2)·(1 − b²)/(2b).
            let d = chord / 2.0 * (1.0 - b * b) / (2.0 * b);
            let (cx, cy) = (
                (v.x + w.x) / 2.0 - dy / chord * d,
                (v.y + w.y) / 2.0 + dx / chord * d,
            );
            let a0 = (v.y - cy).atan2(v.x - cx);
            for k in 1..segs {
                let a = a0 + theta * (k as f64) / (segs as f64);
                out.push((cx + radius * a.cos(), cy + radius * a.sin()));
            }
        }
        if *total + out.len() > MAX_VERTICES {
            return Err(DxfImportError::TooManyVertices {
                limit: MAX_VERTICES,
            });
        }
    }
    *total += out.len();
    Ok(out)
}

/// The short name of a DXF unit; `None` for unitless drawings.
pub fn units_name(u: Units) -> Option<String> {
    let s = match u {
        Units::Unitless => return None,
        Units::Inches => "in",
        Units::Feet => "ft",
        Units::Miles => "mi",
        Units::Millimeters => "mm",
        Units::Centimeters => "cm",
        Units::Meters => "m",
        Units::Kilometers => "km",
        Units::Microinches => "uin",
        Units::Mils => "mil",
        Units::Yards => "yd",
        Units::Angstroms => "angstrom",
        Units::Nanometers => "nm",
        Units::Microns => "um",
        Units::Decimeters => "dm",
        Units::Decameters => "dam",
        Units::Hectometers => "hm",
        Units::Gigameters => "Gm",
        Units::AstronomicalUnits => "au",
        Units::LightYears => "ly",
        Units::Parsecs => "pc",
        Units::USSurveyFeet => "us_survey_ft",
        Units::USSurveyInch => "us_survey_in",
        Units::USSurveyYard => "us_survey_yd",
        Units::USSurveyMile => "us_survey_mi",
    };
    Some(s.to_string())
}

/// A closed `LWPOLYLINE` with these vertices.
fn closed_lwpolyline(vertices: Vec<dxf::LwPolylineVertex>) -> dxf::entities::LwPolyline {
    let mut p = dxf::entities::LwPolyline {
        vertices,
        ..Default::default()
    };
    p.set_is_closed(true);
    p
}

/// The example bracket drawing (`examples/parts/bracket.dxf`): an 80 × 40
/// plate whose right end is a semicircle of radius 20 (one bulge), with a
/// 10 × 10 square hole, in millimeters. Used by tests and to regenerate the
/// example file.
pub fn bracket_drawing() -> Drawing {
    use dxf::LwPolylineVertex;
    let mut drawing = Drawing::new();
    drawing.header.version = dxf::enums::AcadVersion::R2000;
    drawing.header.default_drawing_units = Units::Millimeters;
    let vertex = |x: f64, y: f64, bulge: f64| LwPolylineVertex {
        x,
        y,
        bulge,
        ..Default::default()
    };
    let outline = closed_lwpolyline(vec![
        vertex(0.0, 0.0, 0.0),
        vertex(60.0, 0.0, 1.0),
        vertex(60.0, 40.0, 0.0),
        vertex(0.0, 40.0, 0.0),
    ]);
    drawing.add_entity(Entity::new(EntityType::LwPolyline(outline)));
    let hole = closed_lwpolyline(vec![
        vertex(15.0, 15.0, 0.0),
        vertex(15.0, 25.0, 0.0),
        vertex(25.0, 25.0, 0.0),
        vertex(25.0, 15.0, 0.0),
    ]);
    drawing.add_entity(Entity::new(EntityType::LwPolyline(hole)));
    drawing
}

#[cfg(test)]
mod tests {
    use super::*;
    use dxf::LwPolylineVertex;
    use dxf::entities::LwPolyline;

    fn bytes_of(d: &Drawing) -> Vec<u8> {
        let mut out = Vec::new();
        d.save(&mut out).unwrap();
        out
    }

    #[test]
    fn bracket_imports_with_flattened_arc_and_hole() {
        let bytes = bytes_of(&bracket_drawing());
        let imp = import_dxf(&bytes, &DxfOptions::default()).unwrap();
        assert_eq!(imp.units.as_deref(), Some("mm"));
        assert_eq!(imp.arcs_flattened, 1);
        assert_eq!(imp.region.holes.len(), 1);
        assert_eq!(imp.chord_tolerance, DEFAULT_CHORD_TOLERANCE);
        // Semicircle of radius 20 at tolerance 0.01: half-angle acos(1 − 0.0005)
        // ≈ 0.031624, so ⌈π / 0.063249⌉ = 50 chords, 49 inserted points.
        assert_eq!(imp.region.outline.len(), 4 + 49);
        // Every inserted point is on the circle about (60, 20) up to rounding,
        // and the chord sagitta is within tolerance.
        for p in &imp.region.outline[2..51] {
            let (x, y) = (p.x.to_f64() - 60.0, p.y.to_f64() - 20.0);
            assert!(((x * x + y * y).sqrt() - 20.0).abs() < 1e-9);
            assert!(x > 0.0);
        }
        let coarse = import_dxf(
            &bytes,
            &DxfOptions {
                chord_tolerance: 100.0,
            },
        )
        .unwrap();
        assert_eq!(coarse.region.outline.len(), 4 + 1); // at least one chord per 90°
    }

    #[test]
    fn open_and_missing_loops_and_bad_input() {
        let mut d = Drawing::new();
        d.header.version = dxf::enums::AcadVersion::R2000;
        let p = LwPolyline {
            vertices: vec![
                LwPolylineVertex {
                    x: 0.0,
                    y: 0.0,
                    ..Default::default()
                },
                LwPolylineVertex {
                    x: 1.0,
                    y: 0.0,
                    ..Default::default()
                },
                LwPolylineVertex {
                    x: 1.0,
                    y: 1.0,
                    ..Default::default()
                },
            ],
            ..Default::default()
        };
        d.add_entity(Entity::new(EntityType::LwPolyline(p)));
        let e = import_dxf(&bytes_of(&d), &DxfOptions::default()).unwrap_err();
        assert!(
            matches!(e, DxfImportError::OpenPolyline { vertices: 3, .. }),
            "{e}"
        );
        assert!(e.to_string().contains("open polyline"));
        assert!(e.to_string().contains("entity #0 (LWPOLYLINE"));

        let empty = import_dxf(&bytes_of(&Drawing::new()), &DxfOptions::default()).unwrap_err();
        assert!(matches!(empty, DxfImportError::NoClosedLoop { .. }));
        let garbage = import_dxf(
            b"0\nSECTION\n2\nENTITIES\n0\nLWPOLYLINE\n10\nnot-a-number\n",
            &DxfOptions::default(),
        );
        assert!(garbage.is_err());
        let bad_tol = import_dxf(
            &bytes_of(&bracket_drawing()),
            &DxfOptions {
                chord_tolerance: f64::NAN,
            },
        )
        .unwrap_err();
        assert!(matches!(bad_tol, DxfImportError::BadTolerance(_)));
        let tiny = import_dxf(
            &bytes_of(&bracket_drawing()),
            &DxfOptions {
                chord_tolerance: 1e-300,
            },
        )
        .unwrap_err();
        assert!(
            matches!(tiny, DxfImportError::TooManySegments { .. }),
            "{tiny}"
        );
    }

    #[test]
    fn stray_loop_and_mirrored_extrusion() {
        let mut d = bracket_drawing();
        let far = closed_lwpolyline(
            [(200.0, 0.0), (210.0, 0.0), (210.0, 10.0)]
                .iter()
                .map(|&(x, y)| LwPolylineVertex {
                    x,
                    y,
                    ..Default::default()
                })
                .collect(),
        );
        d.add_entity(Entity::new(EntityType::LwPolyline(far)));
        let e = import_dxf(&bytes_of(&d), &DxfOptions::default()).unwrap_err();
        assert!(
            matches!(e, DxfImportError::LoopOutsideOutline { .. }),
            "{e}"
        );

        let mut d = Drawing::new();
        d.header.version = dxf::enums::AcadVersion::R2000;
        let p = LwPolyline {
            vertices: [(1.0, 0.0), (2.0, 0.0), (2.0, 1.0), (1.0, 0.0)]
                .iter()
                .map(|&(x, y)| LwPolylineVertex {
                    x,
                    y,
                    ..Default::default()
                })
                .collect(),
            extrusion_direction: dxf::Vector::new(0.0, 0.0, -1.0),
            ..Default::default()
        };
        d.add_entity(Entity::new(EntityType::LwPolyline(p)));
        // Not flagged closed, but last == first: taken as closed; −z mirrors x.
        let imp = import_dxf(&bytes_of(&d), &DxfOptions::default()).unwrap();
        assert_eq!(imp.region.outline[1], QPoint::from_ints(-2, 0));
        assert_eq!(imp.region.outline.len(), 3);
        assert_eq!(imp.units, None);
    }
}
