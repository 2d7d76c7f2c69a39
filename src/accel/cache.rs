//! The size of the last-level CPU cache: BVH traversals prefetch only for trees larger than it
//! (`Accel::prefetch`).

/// The size of the largest CPU cache (Linux: sysfs, read once), or 32 MiB where it is not
/// known.
pub(super) fn last_level_cache_bytes() -> usize {
    static BYTES: std::sync::OnceLock<usize> = std::sync::OnceLock::new();
    *BYTES.get_or_init(|| {
        (0..8)
            .filter_map(|i| {
                let s = std::fs::read_to_string(format!(
                    "/sys/devices/system/cpu/cpu0/cache/index{i}/size"
                ))
                .ok()?;
                parse_cache_size(s.trim())
            })
            .max()
            .unwrap_or(32 << 20)
    })
}

/// A sysfs cache size such as `32768K` or `1M` in bytes.
fn parse_cache_size(s: &str) -> Option<usize> {
    let (digits, unit) = match s.char_indices().find(|(_, c)| !c.is_ascii_digit()) {
        Some((i, _)) => s.split_at(i),
        None => (s, ""),
    };
    let n: usize = digits.parse().ok()?;
    let k = match unit {
        "" => 1,
        "K" => 1 << 10,
        "M" => 1 << 20,
        "G" => 1 << 30,
        _ => return None,
    };
    n.checked_mul(k)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn cache_sizes_parse_as_sysfs_writes_them() {
        assert_eq!(parse_cache_size("32768K"), Some(32 << 20));
        assert_eq!(parse_cache_size("1M"), Some(1 << 20));
        assert_eq!(parse_cache_size("512"), Some(512));
        assert_eq!(parse_cache_size("12X"), None);
        assert_eq!(parse_cache_size(""), None);
        assert!(last_level_cache_bytes() >= 1 << 10);
    }
}
