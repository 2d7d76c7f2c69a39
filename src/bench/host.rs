//! What the bench records about the machine and its own process: CPU model, load average, the
//! time of the run and the CPU seconds the process has used (`getrusage`).

use std::path::PathBuf;
use std::time::SystemTime;

use crate::{Error, Result};

/// The 1, 5 and 15 minute load averages (`/proc/loadavg`), or `unknown`.
pub fn loadavg() -> String {
    std::fs::read_to_string("/proc/loadavg")
        .map(|s| s.split_whitespace().take(3).collect::<Vec<_>>().join(" "))
        .unwrap_or_else(|_| "unknown".into())
}

/// The CPU model and the number of threads available.
pub fn machine() -> String {
    let cpu = std::fs::read_to_string("/proc/cpuinfo")
        .ok()
        .and_then(|s| {
            s.lines()
                .find(|l| l.starts_with("model name"))
                .and_then(|l| l.split(':').nth(1))
                .map(|m| m.trim().to_string())
        })
        .unwrap_or_else(|| "unknown CPU".into());
    let n = std::thread::available_parallelism()
        .map(|n| n.get())
        .unwrap_or(1);
    format!("{cpu}, {n} threads available")
}

/// Now (UTC) as `YYYY-MM-DD HH:MM UTC`.
pub fn utc_now() -> String {
    utc_minute(SystemTime::now())
}

/// `t` (UTC) as `YYYY-MM-DD HH:MM UTC`: RFC 3339 (`YYYY-MM-DDTHH:MM:SSZ`) cut to the minute.
fn utc_minute(t: SystemTime) -> String {
    let s = humantime::format_rfc3339_seconds(t).to_string();
    format!("{} {} UTC", &s[..10], &s[11..16])
}

/// This process's resource usage (`getrusage(RUSAGE_SELF)`: all threads), if the call works.
fn rusage() -> Option<libc::rusage> {
    let mut ru = std::mem::MaybeUninit::<libc::rusage>::zeroed();
    // SAFETY: getrusage writes one `rusage` into the pointer it is given, which points to one.
    let ok = unsafe { libc::getrusage(libc::RUSAGE_SELF, ru.as_mut_ptr()) } == 0;
    // SAFETY: zero is a valid `rusage`, and on success the kernel filled it in.
    ok.then(|| unsafe { ru.assume_init() })
}

/// CPU seconds (user + system) this process has used so far, all threads; NaN where
/// unavailable.
pub fn process_cpu_seconds() -> f64 {
    let secs = |t: libc::timeval| t.tv_sec as f64 + t.tv_usec as f64 * 1e-6;
    rusage().map_or(f64::NAN, |ru| secs(ru.ru_utime) + secs(ru.ru_stime))
}

/// This executable, for the child processes of the probes.
pub fn current_exe() -> Result<PathBuf> {
    std::env::current_exe().map_err(|e| Error::Other(format!("current_exe: {e}")))
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::time::{Duration, UNIX_EPOCH};

    #[test]
    fn utc_minute_is_the_calendar_time() {
        let t = UNIX_EPOCH + Duration::from_secs(1_000_000_000);
        assert_eq!(utc_minute(t), "2001-09-09 01:46 UTC");
        assert_eq!(utc_minute(UNIX_EPOCH), "1970-01-01 00:00 UTC");
    }

    #[test]
    fn rusage_counts_this_process() {
        let c = process_cpu_seconds();
        assert!(c.is_finite() && c >= 0.0, "{c}");
        // Some work, so that the count moves (it has microsecond resolution).
        let mut x = 0u64;
        for i in 0..20_000_000u64 {
            x = std::hint::black_box(x.wrapping_mul(31).wrapping_add(i));
        }
        std::hint::black_box(x);
        assert!(process_cpu_seconds() > c);
    }
}
