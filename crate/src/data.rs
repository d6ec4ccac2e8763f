//! Records out as CSV. The first three columns are the measurement format ARC Lab
//! reads back (`t` \[s\], `u` \[V\], `x` \[m\], measured position), so any simulated run is
//! also a measurement; the other columns carry the simulator's truth and internals.

use std::fmt::Write as _;
use std::io::Write;

use crate::error::{Error, Result};
use crate::sim::Trace;

/// Writes `trace` as CSV to `out`, after `#` comment lines from `comments`.
///
/// # Errors
/// When writing fails.
pub fn write_trace_csv<W: Write>(trace: &Trace, comments: &[String], mut out: W) -> Result<()> {
    let io = |e: std::io::Error| Error::Io(format!("writing CSV: {e}"));
    for c in comments {
        writeln!(out, "# {c}").map_err(io)?;
    }
    let mut header =
        String::from("t,u,x,v,yd,vd,ad,phase,x_true,v_true,e,e_true,z,z_hat,friction,disturbance,u_applied");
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
    .map_err(io)?;
    writeln!(out, "{header}").map_err(io)?;
    let mut line = String::with_capacity(512);
    for k in 0..trace.len() {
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
        writeln!(out, "{line}").map_err(io)?;
    }
    Ok(())
}
