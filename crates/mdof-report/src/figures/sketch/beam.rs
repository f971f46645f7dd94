//! A beam with its supports and lumped masses at scale, their deflections as arrows.

use super::ink;
use super::labels::{label_of, Placer};
use super::symbols::{arrow, fit, ground, value};
use crate::figures::scene::{Anchor, Colour, Label, Rect, Scene, Stroke};
use crate::figures::{MARGIN, WIDTH};
use mdof_algebra::Var;
use mdof_input::schema::{BeamSpec, Problem, Support};

/// A beam's sketch: its supports, the lumped masses at scale, their deflections as arrows.
pub(crate) fn beam(
    problem: &Problem,
    spec: &BeamSpec,
    stations: &[(f64, String)],
    v: &dyn Fn(Var) -> Option<f64>,
) -> Option<Scene> {
    let n = problem.coordinates.len();
    if n > 16 || stations.len() != n {
        return None;
    }
    let length = value(v, &spec.length.value);
    if length <= 0.0 {
        return None;
    }
    let (x0, x1) = (MARGIN + 40.0, WIDTH - MARGIN - 40.0);
    let y = MARGIN + 50.0;
    let mut scene = Scene::new(WIDTH);
    let mut placer = Placer {
        taken: Vec::new(),
        width: WIDTH,
    };
    scene.line((x0, y), (x1, y), ink(3.0));
    let support = |scene: &mut Scene, x: f64, outward: f64, clamped: bool| {
        if clamped {
            ground(scene, (x, y), (0.0, 1.0), (outward, 0.0), 22.0);
        } else {
            let (h, b) = (11.0, 7.0);
            scene.polygon(
                vec![(x, y + 1.5), (x - b, y + h), (x + b, y + h)],
                Stroke::solid(Colour::Grey, 1.5),
                Some(Colour::White),
            );
            ground(scene, (x, y + h), (1.0, 0.0), (0.0, 1.0), 11.0);
        }
    };
    match spec.support {
        Support::Cantilever => support(&mut scene, x0, -1.0, true),
        Support::SimplySupported => {
            support(&mut scene, x0, -1.0, false);
            support(&mut scene, x1, 1.0, false);
        }
        Support::ClampedClamped => {
            support(&mut scene, x0, -1.0, true);
            support(&mut scene, x1, 1.0, true);
        }
    }
    for (i, (at, label)) in stations.iter().enumerate() {
        let x = x0 + (x1 - x0) * (at / length).clamp(0.0, 1.0);
        let (w, h) = (if n <= 6 { 34.0 } else { 22.0 }, 22.0);
        let r = Rect::new((x - w / 2.0, y - 1.5 - h), (x + w / 2.0, y - 1.5));
        scene.rect(r, Some(Colour::White), Some(ink(1.2)));
        placer.place(
            &mut scene,
            label_of(label),
            &[
                ((x, y - h - 8.0), Anchor::Middle),
                ((x, y - h - 22.0), Anchor::Middle),
            ],
        );
        arrow(&mut scene, (x, y + 6.0), (x, y + 30.0), Colour::Blue);
        placer.place(
            &mut scene,
            Label::symbol(problem.coordinates[i].name.clone()),
            &[
                ((x + 4.0, y + 30.0), Anchor::Start),
                ((x - 4.0 - 20.0, y + 30.0), Anchor::Start),
            ],
        );
    }
    let lab = Label::symbol(spec.length.text.trim().to_string());
    scene.line(
        (x0, y + 48.0),
        (x1, y + 48.0),
        Stroke::solid(Colour::Muted, 0.8),
    );
    scene.line(
        (x0, y + 44.0),
        (x0, y + 52.0),
        Stroke::solid(Colour::Muted, 0.8),
    );
    scene.line(
        (x1, y + 44.0),
        (x1, y + 52.0),
        Stroke::solid(Colour::Muted, 0.8),
    );
    placer.place(
        &mut scene,
        lab,
        &[(((x0 + x1) / 2.0, y + 64.0), Anchor::Middle)],
    );
    fit(scene, &placer)
}
