//! The Slurm recipe (scripts/farm-slurm.sh) on a real single-node cluster that
//! scripts/slurm-local.sh brings up on this machine: a 4-tile × 2-batch job array and its
//! dependent merge, against the single-process render, bit for bit; then the same with one task
//! requeued (`scontrol requeue`, as a pre-emption) while it renders. Fails, never skips, when
//! the cluster cannot start (not root, no Slurm packages and no apt-get): its reason is in the
//! message.

use std::path::{Path, PathBuf};
use std::process::{Command, Output};
use std::time::{Duration, Instant};

#[path = "support/scratch.rs"]
mod scratch;

const SCENE: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/models/room.gltf");
const SCRIPTS: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/scripts");
const SNELL: &str = env!("CARGO_BIN_EXE_snell");

fn bits(path: &Path) -> Vec<u32> {
    let (film, _) = snell::output::exr::read_film(path)
        .unwrap_or_else(|e| panic!("read {}: {e}", path.display()));
    let mut v: Vec<u32> = film.beauty.iter().flatten().map(|x| x.to_bits()).collect();
    v.extend(film.albedo.iter().flatten().map(|x| x.to_bits()));
    v.extend(film.normal.iter().flatten().map(|x| x.to_bits()));
    v.extend(film.depth.iter().map(|x| x.to_bits()));
    v
}

fn text(o: &Output) -> String {
    format!(
        "{}{}",
        String::from_utf8_lossy(&o.stdout),
        String::from_utf8_lossy(&o.stderr)
    )
}

/// The cluster, taken down (its jobs cancelled, the daemons it started stopped) when dropped,
/// also when an assertion fails.
struct Cluster {
    state: PathBuf,
}

impl Cluster {
    fn up(state: PathBuf) -> Cluster {
        let o = Command::new("bash")
            .arg(format!("{SCRIPTS}/slurm-local.sh"))
            .arg("up")
            .arg(&state)
            .output()
            .expect("run bash");
        let cluster = Cluster { state };
        assert!(
            o.status.success(),
            "the local Slurm cluster did not start (scripts/slurm-local.sh up: needs root and \
             the Debian packages slurmctld, slurmd, slurm-client, munge):\n{}",
            text(&o)
        );
        cluster
    }

    fn conf(&self) -> PathBuf {
        self.state.join("slurm.conf")
    }

    /// A Slurm client command against this cluster.
    fn run(&self, program: &str, args: &[&str]) -> Output {
        Command::new(program)
            .args(args)
            .env("SLURM_CONF", self.conf())
            .output()
            .unwrap_or_else(|e| panic!("run {program}: {e}"))
    }

    /// `JobState` and `Reason` of a job (`ID` or `ARRAY_TASK`), as `scontrol` reports them.
    fn state(&self, job: &str) -> (String, String) {
        let o = self.run("scontrol", &["show", "job", "-o", job]);
        let s = String::from_utf8_lossy(&o.stdout).to_string();
        let field = |k: &str| {
            s.split_whitespace()
                .find_map(|f| f.strip_prefix(k))
                .unwrap_or("")
                .to_string()
        };
        (field("JobState="), field("Reason="))
    }

    /// Waits until the job has ended; its final state.
    fn wait(&self, job: &str, timeout: Duration) -> String {
        let t = Instant::now();
        loop {
            let (s, _) = self.state(job);
            match s.as_str() {
                "PENDING" | "CONFIGURING" | "RUNNING" | "COMPLETING" | "REQUEUED" | "" => {}
                _ => return s,
            }
            assert!(
                t.elapsed() < timeout,
                "job {job} still {s} after {timeout:?}"
            );
            std::thread::sleep(Duration::from_millis(200));
        }
    }

    /// Submits the farm: 4 tiles × 2 batches of 8 spp at 48 pixels wide, parts in `work`,
    /// rendered by `snell` (the binary or a stand-in). The array's and the merge's job IDs.
    fn farm(&self, snell: &Path, work: &Path, out: &Path) -> (String, String) {
        let o = Command::new("bash")
            .arg(format!("{SCRIPTS}/farm-slurm.sh"))
            .args(["-n", "4", "-m", "2", "-s", "8", "-b"])
            .arg(snell)
            .arg("-w")
            .arg(work)
            .arg(SCENE)
            .arg(out)
            .args(["--", "--width", "48"])
            .env("SLURM_CONF", self.conf())
            .output()
            .expect("run bash");
        assert!(o.status.success(), "farm-slurm.sh: {}", text(&o));
        let ids = String::from_utf8_lossy(&o.stdout).to_string();
        let mut ids = ids.split_whitespace().map(str::to_string);
        match (ids.next(), ids.next()) {
            (Some(a), Some(m)) => (a, m),
            _ => panic!("farm-slurm.sh printed no job IDs: {}", text(&o)),
        }
    }

    fn logs(&self, work: &Path) -> String {
        let mut s = String::new();
        for f in ["part-5.log", "merge.log"] {
            let p = work.join("logs").join(f);
            s += &format!(
                "--- {}\n{}",
                p.display(),
                std::fs::read_to_string(&p).unwrap_or_default()
            );
        }
        // The controller's view (requeues, dependencies, exit codes): the job logs alone do not
        // say why a merge was cancelled.
        let p = self.state.join("slurmctld.log");
        let ctld = std::fs::read_to_string(&p).unwrap_or_default();
        let lines: Vec<&str> = ctld.lines().collect();
        s += &format!(
            "--- {} (last 40 lines)\n{}\n",
            p.display(),
            lines[lines.len().saturating_sub(40)..].join("\n")
        );
        s
    }
}

impl Drop for Cluster {
    fn drop(&mut self) {
        let o = Command::new("bash")
            .arg(format!("{SCRIPTS}/slurm-local.sh"))
            .arg("down")
            .arg(&self.state)
            .output();
        if let Ok(o) = o {
            if !o.status.success() {
                eprintln!("slurm-local.sh down: {}", text(&o));
            }
        }
    }
}

#[test]
fn slurm_job_array_merges_to_the_single_render_also_after_a_requeue() {
    let d = scratch::fresh("snell-slurm");
    let full = d.join("full.exr");
    let o = Command::new(SNELL)
        .args([
            "render", SCENE, "--width", "48", "--spp", "8", "--quiet", "-o",
        ])
        .arg(&full)
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", text(&o));
    // Not under `d`, which is emptied: a run that was killed before its teardown left the PIDs
    // of its daemons here, and `up` stops those before it starts its own.
    let cluster = Cluster::up(scratch::shared("snell-slurm-cluster"));
    let minute = Duration::from_secs(60);

    let (work, farm) = (d.join("parts"), d.join("farm.exr"));
    let (_, merge) = cluster.farm(Path::new(SNELL), &work, &farm);
    let end = cluster.wait(&merge, minute);
    assert_eq!(
        end,
        "COMPLETED",
        "merge job {merge}\n{}",
        cluster.logs(&work)
    );
    let parts = std::fs::read_dir(&work)
        .unwrap()
        .filter(|e| {
            e.as_ref()
                .unwrap()
                .path()
                .extension()
                .is_some_and(|x| x == "exr")
        })
        .count();
    assert_eq!(parts, 8);
    assert_eq!(
        bits(&farm),
        bits(&full),
        "the farm's frame differs from the single render"
    );

    // Pre-emption: task 5 (tile 2, samples 4..8) is requeued while it renders. A stand-in for
    // snell makes that task's first run long enough to catch running (samples 4..12800
    // instead of 4..8, so it is still rendering a second after it started) and leaves a
    // marker when it starts. SIGTERM makes snell write its partial part; the second run must
    // see it, render 4..8 again, and the merge must still give the single render's bits.
    let (work, farm) = (d.join("parts-requeue"), d.join("farm-requeue.exr"));
    let started = d.join("task-5-started");
    let standin = d.join("slow-first-run.sh");
    std::fs::write(
        &standin,
        format!(
            r#"#!/bin/bash
if [ "$SLURM_ARRAY_TASK_ID" = 5 ] && [ ! -e '{started}' ]; then
    touch '{started}'
    args=() prev=""
    for a in "$@"; do
        case $prev in
            --spp) a=12800 ;;
            --sample-range) a=4..12800 ;;
        esac
        args+=("$a") prev=$a
    done
    exec '{SNELL}' "${{args[@]}}"
fi
exec '{SNELL}' "$@"
"#,
            started = started.display()
        ),
    )
    .unwrap();
    use std::os::unix::fs::PermissionsExt;
    std::fs::set_permissions(&standin, std::fs::Permissions::from_mode(0o755)).unwrap();
    let (array, merge) = cluster.farm(&standin, &work, &farm);
    let task = format!("{array}_5");
    let t = Instant::now();
    while !started.exists() {
        let (s, _) = cluster.state(&task);
        assert!(
            t.elapsed() < minute && matches!(s.as_str(), "PENDING" | "CONFIGURING" | "RUNNING"),
            "task {task} did not start rendering ({s})\n{}",
            cluster.logs(&work)
        );
        std::thread::sleep(Duration::from_millis(50));
    }
    std::thread::sleep(Duration::from_secs(1));
    assert_eq!(cluster.state(&task).0, "RUNNING", "{}", cluster.logs(&work));
    let o = cluster.run("scontrol", &["requeue", &task]);
    assert!(o.status.success(), "scontrol requeue {task}: {}", text(&o));
    // Slurm holds a requeued job back for two minutes (its begin time); start it now, but not
    // within two seconds of the requeue. The requeue revokes the task's credential as of its
    // second, and slurmd refuses a launch whose credential is from that second or before
    // ("Killing non-startable batch job: Job credential revoked"): the task fails, and
    // `afterok` cancels the merge (docs/farm.md).
    let t = Instant::now();
    loop {
        let (s, reason) = cluster.state(&task);
        if s == "PENDING" && reason == "BeginTime" && t.elapsed() >= Duration::from_secs(2) {
            let o = cluster.run(
                "scontrol",
                &["update", &format!("jobid={task}"), "StartTime=now"],
            );
            assert!(o.status.success(), "scontrol update {task}: {}", text(&o));
        } else if s != "PENDING"
            && s != "COMPLETING"
            && s != "REQUEUED"
            && t.elapsed() > Duration::from_secs(1)
        {
            break;
        }
        assert!(t.elapsed() < minute, "task {task} still {s} ({reason})");
        std::thread::sleep(Duration::from_millis(200));
    }
    let end = cluster.wait(&merge, minute);
    let logs = cluster.logs(&work);
    assert_eq!(end, "COMPLETED", "merge job {merge}\n{logs}");
    // The first run was interrupted and wrote its samples; the second found that part partial.
    assert!(logs.contains("interrupted: writing the "), "{logs}");
    assert!(
        logs.contains("(run 2)") && logs.contains("is a partial part: samples 4.."),
        "{logs}"
    );
    assert!(logs.contains("rendering samples 4..8 again"), "{logs}");
    assert_eq!(
        bits(&farm),
        bits(&full),
        "the farm's frame after the requeue differs from the single render"
    );
}
