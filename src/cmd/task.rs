//! Which share of the work this process does: `K/N` on the command line
//! (the K-th of N, counted from 1), or `auto` from the scheduler's
//! environment, so that one command line serves every task of an array job.
//!
//! | argument | share |
//! |---|---|
//! | `K/N` | the K-th of N (1 ≤ K ≤ N) |
//! | `auto` | from the environment, below |
//! | `auto/N` | the index from the environment, N from the command line |
//!
//! The environment, in this order:
//! - **Slurm** job arrays (`sbatch --array=A-B[:S]`): `SLURM_ARRAY_TASK_ID`,
//!   `SLURM_ARRAY_TASK_MIN`, `SLURM_ARRAY_TASK_STEP` (1 if unset) and
//!   `SLURM_ARRAY_TASK_COUNT`: K = (ID − MIN) / STEP + 1, N = COUNT. An
//!   array given as a list with gaps (`--array=1,4,9`) has no such K and is
//!   refused; `auto/N` must agree with COUNT.
//! - **Kubernetes** Indexed Jobs (`completionMode: Indexed`):
//!   `JOB_COMPLETION_INDEX` (from 0), K = index + 1. Kubernetes does not
//!   put the number of completions in the environment: N comes from
//!   `auto/N` or from `FABRICGEN_TASK_COUNT`.
//!
//! A share of `n` items (samples, rows, prompts) is the contiguous range
//! `⌊(K−1)·n/N⌋ .. ⌊K·n/N⌋`: the N shares are disjoint, cover `0..n` and
//! differ in size by at most one.

use std::ops::Range;

/// The K-th of N shares, K counted from 0 here.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Share {
    /// K − 1.
    pub index: u32,
    /// N.
    pub count: u32,
}

impl Share {
    /// This share of `0..n`.
    pub fn range(&self, n: u32) -> Range<u32> {
        let at = |k: u32| (k as u64 * n as u64 / self.count as u64) as u32;
        at(self.index)..at(self.index + 1)
    }

    /// `K/N`, as on the command line.
    pub fn label(&self) -> String {
        format!("{}/{}", self.index + 1, self.count)
    }

    /// `K-of-N`, for file names.
    pub fn file_label(&self) -> String {
        format!("{}-of-{}", self.index + 1, self.count)
    }
}

/// A share as given on the command line.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ShareArg {
    /// `K/N`.
    Fixed(Share),
    /// `auto` or `auto/N`.
    Auto(Option<u32>),
}

fn count(s: &str) -> Result<u32, String> {
    match s.trim().parse::<u32>() {
        Ok(n) if n >= 1 => Ok(n),
        _ => Err(format!("the count {s:?} is not a whole number ≥ 1")),
    }
}

/// Parses `K/N`, `auto` or `auto/N`.
pub fn parse_share(s: &str) -> Result<ShareArg, String> {
    let expect = "expected K/N (the K-th of N, from 1/N to N/N), auto or auto/N";
    if s.trim() == "auto" {
        return Ok(ShareArg::Auto(None));
    }
    let Some((k, n)) = s.split_once('/') else {
        return Err(format!("{s:?}: {expect}"));
    };
    let n = count(n).map_err(|e| format!("{s:?}: {e}; {expect}"))?;
    if k.trim() == "auto" {
        return Ok(ShareArg::Auto(Some(n)));
    }
    match k.trim().parse::<u32>() {
        Ok(k) if (1..=n).contains(&k) => Ok(ShareArg::Fixed(Share {
            index: k - 1,
            count: n,
        })),
        _ => Err(format!(
            "{s:?}: K must be a whole number in 1..={n}; {expect}"
        )),
    }
}

/// The share of `arg`, with the environment read through `env`; also says
/// where it came from (for the log).
pub fn resolve(
    arg: ShareArg,
    env: &dyn Fn(&str) -> Option<String>,
) -> Result<(Share, String), String> {
    let given = match arg {
        ShareArg::Fixed(s) => return Ok((s, "the command line".into())),
        ShareArg::Auto(n) => n,
    };
    let var = |name: &str| -> Result<Option<u64>, String> {
        match env(name) {
            None => Ok(None),
            Some(v) => v
                .trim()
                .parse::<u64>()
                .map(Some)
                .map_err(|_| format!("{name}={v:?} is not a whole number")),
        }
    };
    if let Some(id) = var("SLURM_ARRAY_TASK_ID")? {
        let min = var("SLURM_ARRAY_TASK_MIN")?.ok_or(
            "SLURM_ARRAY_TASK_ID is set but SLURM_ARRAY_TASK_MIN is not: not a Slurm array task?",
        )?;
        let step = var("SLURM_ARRAY_TASK_STEP")?.unwrap_or(1).max(1);
        let n = var("SLURM_ARRAY_TASK_COUNT")?
            .ok_or("SLURM_ARRAY_TASK_ID is set but SLURM_ARRAY_TASK_COUNT is not")?;
        if id < min || (id - min) % step != 0 {
            return Err(format!(
                "Slurm array task {id} is not MIN + k·STEP ({min} + k·{step}): give the array as a range A-B[:S], not a list"
            ));
        }
        let index = (id - min) / step;
        if index >= n || n > u32::MAX as u64 {
            return Err(format!(
                "Slurm array task {id} is number {} of only {n} (MIN {min}, STEP {step}): give the array as a range A-B[:S], not a list",
                index + 1
            ));
        }
        if let Some(g) = given {
            if g as u64 != n {
                return Err(format!(
                    "auto/{g} disagrees with the Slurm array's {n} tasks (SLURM_ARRAY_TASK_COUNT)"
                ));
            }
        }
        let share = Share {
            index: index as u32,
            count: n as u32,
        };
        return Ok((share, format!("Slurm array task {id}")));
    }
    if let Some(index) = var("JOB_COMPLETION_INDEX")? {
        let n = match (given, env("FABRICGEN_TASK_COUNT")) {
            (Some(n), _) => n,
            (None, Some(v)) => count(&v).map_err(|e| format!("FABRICGEN_TASK_COUNT: {e}"))?,
            (None, None) => {
                return Err(
                    "JOB_COMPLETION_INDEX is set but the number of tasks is not: \
                     Kubernetes gives only the index; pass auto/N or set FABRICGEN_TASK_COUNT"
                        .into(),
                )
            }
        };
        if index >= n as u64 {
            return Err(format!(
                "JOB_COMPLETION_INDEX={index} is not below the {n} tasks"
            ));
        }
        let share = Share {
            index: index as u32,
            count: n,
        };
        return Ok((share, format!("Kubernetes completion index {index}")));
    }
    Err(
        "`auto` takes the task from a scheduler, but none is in the environment \
         (SLURM_ARRAY_TASK_ID for Slurm arrays, JOB_COMPLETION_INDEX for Kubernetes Indexed Jobs); \
         give K/N instead"
            .into(),
    )
}

/// [`resolve`] with the process environment.
pub fn resolve_env(arg: ShareArg) -> Result<(Share, String), String> {
    resolve(arg, &|k| std::env::var(k).ok())
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::collections::HashMap;

    fn env(pairs: &[(&str, &str)]) -> impl Fn(&str) -> Option<String> {
        let m: HashMap<String, String> = pairs
            .iter()
            .map(|(k, v)| (k.to_string(), v.to_string()))
            .collect();
        move |k| m.get(k).cloned()
    }

    #[test]
    fn shares_partition_any_count() {
        for n in [1u32, 2, 7, 64, 1000] {
            for parts in 1..=9u32 {
                let mut next = 0;
                for index in 0..parts {
                    let r = Share {
                        index,
                        count: parts,
                    }
                    .range(n);
                    assert_eq!(r.start, next);
                    assert!(r.end - r.start <= n / parts + 1);
                    next = r.end;
                }
                assert_eq!(next, n);
            }
        }
    }

    #[test]
    fn command_line_shares() {
        assert_eq!(
            parse_share("2/4"),
            Ok(ShareArg::Fixed(Share { index: 1, count: 4 }))
        );
        assert_eq!(parse_share("auto"), Ok(ShareArg::Auto(None)));
        assert_eq!(parse_share("auto/8"), Ok(ShareArg::Auto(Some(8))));
        for bad in ["0/4", "5/4", "4", "a/4", "1/0", "auto/0", ""] {
            assert!(parse_share(bad).is_err(), "{bad}");
        }
    }

    #[test]
    fn slurm_arrays() {
        let one_based = env(&[
            ("SLURM_ARRAY_TASK_ID", "3"),
            ("SLURM_ARRAY_TASK_MIN", "1"),
            ("SLURM_ARRAY_TASK_COUNT", "4"),
        ]);
        let (s, from) = resolve(ShareArg::Auto(None), &one_based).unwrap();
        assert_eq!(s, Share { index: 2, count: 4 });
        assert!(from.contains("Slurm array task 3"));
        assert!(resolve(ShareArg::Auto(Some(4)), &one_based).is_ok());
        let e = resolve(ShareArg::Auto(Some(5)), &one_based).unwrap_err();
        assert!(e.contains("disagrees"), "{e}");
        // --array=0-6:2 → ids 0, 2, 4, 6
        let stepped = env(&[
            ("SLURM_ARRAY_TASK_ID", "4"),
            ("SLURM_ARRAY_TASK_MIN", "0"),
            ("SLURM_ARRAY_TASK_STEP", "2"),
            ("SLURM_ARRAY_TASK_COUNT", "4"),
        ]);
        assert_eq!(
            resolve(ShareArg::Auto(None), &stepped).unwrap().0,
            Share { index: 2, count: 4 }
        );
        // --array=1,4,9: id 9 is the third of three, not MIN + k·STEP
        let list = env(&[
            ("SLURM_ARRAY_TASK_ID", "9"),
            ("SLURM_ARRAY_TASK_MIN", "1"),
            ("SLURM_ARRAY_TASK_COUNT", "3"),
        ]);
        let e = resolve(ShareArg::Auto(None), &list).unwrap_err();
        assert!(e.contains("not a list"), "{e}");
        // the command line wins over the environment
        assert_eq!(
            resolve(ShareArg::Fixed(Share { index: 0, count: 2 }), &one_based)
                .unwrap()
                .0,
            Share { index: 0, count: 2 }
        );
    }

    #[test]
    fn kubernetes_indexed_jobs() {
        let k8s = env(&[("JOB_COMPLETION_INDEX", "0")]);
        let e = resolve(ShareArg::Auto(None), &k8s).unwrap_err();
        assert!(e.contains("FABRICGEN_TASK_COUNT"), "{e}");
        assert_eq!(
            resolve(ShareArg::Auto(Some(3)), &k8s).unwrap().0,
            Share { index: 0, count: 3 }
        );
        let counted = env(&[("JOB_COMPLETION_INDEX", "2"), ("FABRICGEN_TASK_COUNT", "3")]);
        assert_eq!(
            resolve(ShareArg::Auto(None), &counted).unwrap().0,
            Share { index: 2, count: 3 }
        );
        let over = env(&[("JOB_COMPLETION_INDEX", "3"), ("FABRICGEN_TASK_COUNT", "3")]);
        assert!(resolve(ShareArg::Auto(None), &over).is_err());
        let none = env(&[]);
        let e = resolve(ShareArg::Auto(None), &none).unwrap_err();
        assert!(
            e.contains("SLURM_ARRAY_TASK_ID") && e.contains("JOB_COMPLETION_INDEX"),
            "{e}"
        );
    }
}
