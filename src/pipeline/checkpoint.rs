//! The histogram gate as the solver sees it: the radiosity stage's `Checkpoint` hook,
//! answered by shading the gate's view and comparing region means.

use std::time::Instant;

use crate::radiosity::stop::Checkpoint;
use crate::render::Renderer;
use crate::render::gate::{Gate, Progress, Row};

/// A callback after each evaluated checkpoint.
pub type RowHook<'r> = Box<dyn FnMut(&Row) + 'r>;

/// Renders at checkpoints and says whether the image has settled.
pub struct GateCheckpoint<'r, 'm> {
    /// The gate's view.
    pub renderer: &'r Renderer<'m>,
    /// The gate (histogram rule only; the solver checks the energy rule itself).
    pub gate: Gate,
    /// Evaluate at most every this many iterations (>= 1); calls in between answer "not
    /// settled" so that the solver goes on to the next evaluated checkpoint.
    pub every: usize,
    last: Option<usize>,
    start: Instant,
    /// Called after each evaluated checkpoint (progress bars).
    pub on_row: Option<RowHook<'r>>,
}

impl<'r, 'm> GateCheckpoint<'r, 'm> {
    /// A gate on `renderer`'s view, evaluated every `every` iterations.
    pub fn new(renderer: &'r Renderer<'m>, gate: Gate, every: usize) -> Self {
        GateCheckpoint {
            renderer,
            gate,
            every: every.max(1),
            last: None,
            start: Instant::now(),
            on_row: None,
        }
    }
}

impl Checkpoint for GateCheckpoint<'_, '_> {
    fn checkpoint(&mut self, iteration: u64, exitance: &[[f64; 3]]) -> bool {
        let it = iteration as usize;
        if let Some(l) = self.last
            && it < l + self.every
        {
            return false;
        }
        self.last = Some(it);
        let progress = Progress {
            iteration: it,
            seconds: self.start.elapsed().as_secs_f64(),
            unshot_fraction: f64::NAN,
            estimated_error: f64::NAN,
        };
        self.gate
            .observe_exitance(self.renderer, exitance, progress);
        let row = self.gate.rows.last().expect("a row was just pushed");
        if let Some(f) = self.on_row.as_mut() {
            f(row);
        }
        row.histogram_ok
    }
}
