//! Records out as CSV. The first three columns are the measurement format ARC Lab
//! reads back (`t` \[s\], `u` \[V\], `x` \[m\], measured position), so any simulated run is
//! also a measurement; the other columns carry the simulator's truth and internals.

use std::fmt::Write as _;
use std::io::Write;

use crate::error::{Error, Result};
use crate::sim::run::Trace;

/// Writes `trace` as CSV to `out`, after `#` comment lines from `comments`.
///
/// # Errors
/// When writing fails.
pub fn write_trace_csv<W: Write>(trace: &Trace, comments: &[String], out: W) -> Result<()> {
    let mut w = TraceCsvWriter::new(out, comments, trace, 1)?;
    w.write_rows(trace, trace.len())?;
    w.finish()
}

/// A CSV record written while the run goes: the header once, then the rows of each
/// stretch of samples as [`Simulation::advance`](crate::sim::run::Simulation::advance) adds
/// them, so a long run's file is never built in memory and a run that stops keeps the
/// rows up to where it stopped.
#[derive(Debug)]
pub struct TraceCsvWriter<W: Write> {
    out: W,
    /// Samples of the trace already considered (written or skipped).
    done: usize,
    /// Every how many samples one row is written (1: all).
    every: usize,
    line: String,
}

fn io_err(e: std::io::Error) -> Error {
    Error::Io(format!("writing CSV: {e}"))
}

/// Approximate size of one CSV row of `trace`'s columns \[bytes\], for a file-size estimate
/// before a long run (about 13 characters per number in `{:e}` form).
pub fn csv_row_bytes(trace: &Trace) -> usize {
    (17 + trace.term_names.len() + trace.estimate_names.len()) * 13
}

impl<W: Write> TraceCsvWriter<W> {
    /// Writes the comments and the header for `trace`'s columns (its term and estimate
    /// names; the trace may still be empty). `every` >= 1 keeps one row in `every`.
    ///
    /// # Errors
    /// When writing fails.
    pub fn new(mut out: W, comments: &[String], trace: &Trace, every: usize) -> Result<Self> {
        for c in comments {
            writeln!(out, "# {c}").map_err(io_err)?;
        }
        let mut header = String::from(
            "t,u,x,v,yd,vd,ad,phase,x_true,v_true,e,e_true,z,z_hat,friction,disturbance,u_applied",
        );
        for name in &trace.term_names {
            let _ = write!(header, ",term:{name}");
        }
        for name in &trace.estimate_names {
            let _ = write!(header, ",est:{name}");
        }
        writeln!(
            out,
            "# units: t [s], u [V], x [m] measured, v [m/s] estimated, yd [m], vd [m/s], ad [m/s^2], phase code (0 accel, 1 cruise, 2 decel, 3 dwell, 4 moving), x_true [m], v_true [m/s], e = x - yd [m], e_true [m], z and z_hat [m], friction and disturbance [V], u_applied [V] after saturation and current loop"
        )
        .map_err(io_err)?;
        if every > 1 {
            writeln!(out, "# one sample in {every} (arclab simulate --every {every})").map_err(io_err)?;
        }
        writeln!(out, "{header}").map_err(io_err)?;
        Ok(TraceCsvWriter { out, done: 0, every: every.max(1), line: String::with_capacity(512) })
    }

    /// Writes the rows of samples from the last call up to `upto` (clamped to the
    /// trace's length).
    ///
    /// # Errors
    /// When writing fails.
    pub fn write_rows(&mut self, trace: &Trace, upto: usize) -> Result<()> {
        let upto = upto.min(trace.len());
        for k in self.done..upto {
            if k % self.every != 0 {
                continue;
            }
            self.row(trace, k)?;
        }
        self.done = self.done.max(upto);
        Ok(())
    }

    /// Flushes the output.
    ///
    /// # Errors
    /// When writing fails.
    pub fn finish(mut self) -> Result<()> {
        self.out.flush().map_err(io_err)
    }

    fn row(&mut self, trace: &Trace, k: usize) -> Result<()> {
        let line = &mut self.line;
        line.clear();
        let cols = [
            trace.t_s[k],
            trace.u_v[k],
            trace.x_meas_m[k],
            trace.v_meas_mps[k],
            trace.yd_m[k],
            trace.vd_mps[k],
            trace.ad_mps2[k],
            trace.phase[k],
            trace.x_m[k],
            trace.v_mps[k],
            trace.e_m[k],
            trace.e_true_m[k],
            trace.z_m[k],
            trace.z_hat_m[k],
            trace.friction_v[k],
            trace.disturbance_v[k],
            trace.u_applied_v[k],
        ];
        for (i, v) in cols.iter().enumerate() {
            if i > 0 {
                line.push(',');
            }
            let _ = write!(line, "{v:e}");
        }
        for col in trace.terms.iter().take(trace.term_names.len()).chain(trace.estimates.iter()) {
            let _ = write!(line, ",{:e}", col[k]);
        }
        writeln!(self.out, "{line}").map_err(io_err)
    }
}
