//! Batch runs as a scheduler runs them: `map`/`pareto` shards with their manifests, `--out`
//! written whole or not at all, `merge` refusing every incomplete or mixed set with one line
//! per problem, and the GNU parallel recipe of `docs/batch.md` run for real.

use crate::common::cli;
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

/// A fresh folder of this test's own.
fn folder(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("fracride-batch-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

fn text(path: &Path) -> String {
    std::fs::read_to_string(path).unwrap_or_else(|error| panic!("{}: {error}", path.display()))
}

/// FNV-1a, 64 bit, written here from its definition (offset basis and prime).
fn fnv1a64(bytes: &[u8]) -> u64 {
    bytes.iter().fold(0xcbf2_9ce4_8422_2325, |hash, &byte| {
        (hash ^ u64::from(byte)).wrapping_mul(0x0000_0100_0000_01b3)
    })
}

fn run_ok(args: &[&str]) -> String {
    let (code, stdout, stderr) = cli(args);
    assert_eq!(code, 0, "{args:?}: {stderr}");
    stdout
}

/// `merge`'s exit status and stderr for `files` (and `extra` flags), its stdout checked empty
/// when it refuses.
fn merge(files: &[&Path], extra: &[&str]) -> (i32, String, String) {
    let mut args = vec!["merge"];
    args.extend(files.iter().map(|file| file.to_str().unwrap()));
    args.extend(extra);
    let (code, stdout, stderr) = cli(&args);
    if code != 0 {
        assert!(stdout.is_empty(), "a refused merge writes nothing");
        assert!(
            stderr.lines().all(|line| line.starts_with("error: ")),
            "{stderr}"
        );
    }
    (code, stdout, stderr)
}

#[test]
fn a_batch_file_names_its_run_and_reads_as_the_csv_without_its_comment_lines() {
    assert_eq!(fnv1a64(b""), 0xcbf2_9ce4_8422_2325);
    assert_eq!(
        fnv1a64(b"a"),
        0xaf63_dc4c_8601_ec8c,
        "the published test vector"
    );
    let version = run_ok(&["--version"]);
    let version = version.trim().trim_start_matches("fracride-cli ");
    let args = [
        "map",
        "--x",
        "alpha:0.2:1:4",
        "--y",
        "h2:100:1000:3",
        "--log-y",
        "--k2",
        "15000",
    ];
    let file = run_ok(&args);
    let lines: Vec<&str> = file.lines().collect();
    assert_eq!(lines[0], format!("# fracride map {version}"));
    assert_eq!(
        lines[1],
        "# spec: --x alpha:0.2:1:4 --y h2:100:1000:3 --log-y --metric zc-amplitude"
    );
    assert!(lines[2].starts_with("# model: --alpha "), "{}", lines[2]);
    for flag in ["--k2 15000 ", "--m 1535 ", "--road sine ", "--rear-input "] {
        assert!(lines[2].contains(flag), "{flag} in {}", lines[2]);
    }
    assert_eq!(lines[3], "# shard 0/1: 12 of 12 rows");
    assert_eq!(lines[4], "alpha,h2,zc-amplitude");
    // A reader that skips comment lines (pandas' comment='#') sees the header and 12 rows.
    let body: Vec<&str> = lines
        .iter()
        .copied()
        .filter(|l| !l.starts_with('#'))
        .collect();
    assert_eq!(body.len(), 13);
    let mut hashed = String::new();
    for line in &body {
        hashed.push_str(line);
        hashed.push('\n');
    }
    assert_eq!(
        *lines.last().unwrap(),
        format!(
            "# end: 12 rows, fnv1a64 {:016x}",
            fnv1a64(hashed.as_bytes())
        )
    );
    // The manifest's spec and model lines repeat the run.
    let mut again = vec!["map"];
    again.extend(lines[1].trim_start_matches("# spec: ").split_whitespace());
    again.extend(lines[2].trim_start_matches("# model: ").split_whitespace());
    assert_eq!(run_ok(&again), file);
    // A shard says which it is and how many rows it must hold.
    let shard = run_ok(&[&args[..], &["--shard", "2/5"]].concat());
    assert!(shard.contains("\n# shard 2/5: 2 of 12 rows\n"), "{shard}");
}

#[test]
fn out_is_written_whole_or_not_at_all() {
    let dir = folder("out");
    let path = dir.join("map.csv");
    let path_text = path.to_str().unwrap();
    let args = ["map", "--x", "alpha:0.2:1:3", "--y", "h2:100:1000:2"];
    let (code, stdout, _) = cli(&[&args[..], &["--out", path_text]].concat());
    assert_eq!((code, stdout.as_str()), (0, ""));
    assert_eq!(text(&path), run_ok(&args));
    // A run that fails leaves the earlier file as it was, and no temporary file.
    let before = text(&path);
    let (code, _, stderr) = cli(&["map", "--x", "alpha:0.2:2:3", "--out", path_text]);
    assert_eq!(code, 2, "{stderr}");
    assert_eq!(text(&path), before);
    let names: Vec<String> = std::fs::read_dir(&dir)
        .unwrap()
        .map(|entry| entry.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    assert_eq!(names, ["map.csv"]);
    let (code, _, stderr) = cli(&[&args[..], &["--out", dir.to_str().unwrap()]].concat());
    assert_eq!(code, 2);
    assert!(stderr.contains("is not a file name"), "{stderr}");
}

/// The three shards of a 40 × 30 map, as files in `dir`, and the unsharded map.
fn three_shards(dir: &Path, extra: &[&str]) -> (Vec<PathBuf>, String) {
    let map = [
        &[
            "map",
            "--x",
            "speed-kmh:20:150:40",
            "--y",
            "wavelength:0.5:20:30",
        ][..],
        extra,
    ]
    .concat();
    let whole = run_ok(&map);
    let tag = extra.join("");
    let files = (0..3)
        .map(|shard| {
            let path = dir.join(format!("part{shard}{tag}.csv"));
            let flags = [
                "--shard",
                &format!("{shard}/3"),
                "--out",
                path.to_str().unwrap(),
            ];
            run_ok(&[&map[..], &flags.iter().map(|s| &**s).collect::<Vec<_>>()].concat());
            path
        })
        .collect();
    (files, whole)
}

#[test]
fn merge_joins_the_shards_in_any_order_and_refuses_every_incomplete_or_mixed_set() {
    let dir = folder("merge");
    let (parts, whole) = three_shards(&dir, &[]);
    let [p0, p1, p2] = [&parts[0], &parts[1], &parts[2]];
    let (code, merged, stderr) = merge(&[p2, p0, p1], &[]);
    assert_eq!(code, 0, "{stderr}");
    assert_eq!(merged, whole, "byte for byte");
    assert!(stderr.is_empty(), "{stderr}");

    let refused = |files: &[&Path], expected: &[&str]| {
        let (code, _, stderr) = merge(files, &[]);
        assert_eq!(code, 2, "{files:?}");
        assert_eq!(stderr.lines().count(), expected.len(), "{stderr}");
        for (line, expected) in stderr.lines().zip(expected) {
            assert!(line.contains(expected), "'{expected}' in '{line}'");
        }
    };
    // Two of three: the failed array job is named.
    refused(&[p0, p2], &["missing shards 1 of 0..2"]);
    refused(&[p1], &["missing shards 0, 2 of 0..2"]);
    refused(&[p0, p1, p2, p0], &["shard 0/3 is given twice"]);
    // Another parameter set, another metric: not the same run, whichever flag differs.
    let (other_k2, _) = three_shards(&dir, &["--k2", "15000"]);
    refused(
        &[p0, &other_k2[1], p2],
        &["--k2 15000 against 22741", "missing shards 1"],
    );
    let (other_metric, _) = three_shards(&dir, &["--metric", "z1-amplitude"]);
    refused(
        &[p0, p1, &other_metric[2]],
        &["--metric z1-amplitude", "missing shards 2"],
    );
    let (other_count, _) = (dir.join("part1of4.csv"), ());
    std::fs::write(
        &other_count,
        run_ok(&[
            "map",
            "--x",
            "speed-kmh:20:150:40",
            "--y",
            "wavelength:0.5:20:30",
            "--shard",
            "1/4",
        ]),
    )
    .unwrap();
    refused(
        &[p0, &other_count, p2],
        &["counted alike", "missing shards 1"],
    );

    // Damaged files, each named with what is wrong.
    let damaged = |name: &str, edit: &dyn Fn(&str) -> String| {
        let path = dir.join(name);
        std::fs::write(&path, edit(&text(p1))).unwrap();
        path
    };
    let cut = damaged("cut.csv", &|text| text[..text.len() / 2].to_owned());
    refused(&[p0, &cut, p2], &["cut.csv (shard 1/3): truncated after"]);
    let no_end = damaged("no-end.csv", &|text| {
        text.lines()
            .filter(|line| !line.starts_with("# end"))
            .map(|line| format!("{line}\n"))
            .collect()
    });
    refused(&[p0, &no_end, p2], &["truncated after 400 of 400 rows"]);
    let row = |text: &str, edit: &dyn Fn(&str) -> String| -> String {
        let mut lines: Vec<String> = text.lines().map(str::to_owned).collect();
        lines[10] = edit(&lines[10]);
        lines.iter().map(|line| format!("{line}\n")).collect()
    };
    let changed = damaged("changed.csv", &|text| {
        row(text, &|line| {
            let (coordinates, value) = line.rsplit_once(',').unwrap();
            let value: f64 = value.parse().unwrap();
            format!("{coordinates},{}", value * 1.5)
        })
    });
    refused(&[p0, &changed, p2], &["changed.csv: its end line"]);
    let word = damaged("word.csv", &|text| {
        row(text, &|line| {
            format!("{},abc", line.rsplit_once(',').unwrap().0)
        })
    });
    refused(
        &[p0, &word, p2],
        &["word.csv: row 6 holds 'abc', not a number"],
    );
    let wide = damaged("wide.csv", &|text| row(text, &|line| format!("{line},1")));
    refused(
        &[p0, &wide, p2],
        &["wide.csv: row 6 has 4 cells, the header 3"],
    );
    let moved = damaged("moved.csv", &|text| {
        row(text, &|line| {
            let (_, rest) = line.split_once(',').unwrap();
            format!("150,{rest}")
        })
    });
    refused(
        &[p0, &moved, p2],
        &["moved.csv: row 6 is not row 16 of the table"],
    );
    let old = damaged("old.csv", &|text| {
        text.lines()
            .filter(|line| !line.starts_with('#'))
            .map(|line| format!("{line}\n"))
            .collect()
    });
    refused(
        &[p0, &old, p2],
        &[
            "old.csv: not a fracride map or pareto file",
            "missing shards 1",
        ],
    );
    // Several problems: one line each (the second file for shard 1 is not read).
    refused(
        &[&cut, &word, p0],
        &[
            "shard 1/3 is given twice",
            "cut.csv (shard 1/3): truncated",
            "missing shards 2 of 0..2",
        ],
    );

    // Without shard 1 on purpose: its rows are there with empty values, and it says so.
    let (code, partial, stderr) = merge(&[p0, p2], &["--allow-partial"]);
    assert_eq!(code, 0, "{stderr}");
    assert!(stderr.contains("missing shards 1 of 0..2: 400 of 1200 rows without values"));
    assert!(partial.contains("\n# partial: missing shards 1 of 0..2"));
    let rows: Vec<&str> = partial
        .lines()
        .filter(|l| !l.starts_with('#'))
        .skip(1)
        .collect();
    assert_eq!(rows.len(), 1200);
    let whole_rows: Vec<&str> = whole
        .lines()
        .filter(|l| !l.starts_with('#'))
        .skip(1)
        .collect();
    for (item, (row, whole_row)) in rows.iter().zip(&whole_rows).enumerate() {
        if item % 3 == 1 {
            assert_eq!(*row, format!("{},", whole_row.rsplit_once(',').unwrap().0));
        } else {
            assert_eq!(row, whole_row);
        }
    }
    // A damaged shard is refused even so: delete it to merge without it.
    let (code, _, _) = merge(&[p0, &cut, p2], &["--allow-partial"]);
    assert_eq!(code, 2);
}

#[test]
fn a_pareto_merge_checks_its_shards_and_recomputes_the_front() {
    let dir = folder("pareto");
    let pareto = [
        "pareto",
        "--design",
        "alpha:0.2:1:5",
        "--design",
        "k2=k4:10000:60000:4",
        "--objectives",
        "zc-amplitude,z1-amplitude",
    ];
    let whole = run_ok(&pareto);
    let parts: Vec<PathBuf> = (0..2)
        .map(|shard| {
            let path = dir.join(format!("pareto{shard}.csv"));
            let shard = format!("{shard}/2");
            run_ok(
                &[
                    &pareto[..],
                    &["--shard", &shard, "--out", path.to_str().unwrap()],
                ]
                .concat(),
            );
            path
        })
        .collect();
    let (code, merged, stderr) = merge(&[&parts[1], &parts[0]], &[]);
    assert_eq!(code, 0, "{stderr}");
    assert_eq!(merged, whole);
    let (code, _, stderr) = merge(&[&parts[1]], &[]);
    assert_eq!(code, 2);
    assert!(stderr.contains("missing shards 0 of 0..1"), "{stderr}");
}

/// Waits until `ready` holds, at most 20 s.
fn wait_for(what: &str, ready: impl Fn() -> bool) {
    let start = Instant::now();
    while !ready() {
        assert!(
            start.elapsed() < Duration::from_secs(20),
            "{what} never happened"
        );
        std::thread::sleep(Duration::from_millis(1));
    }
}

#[test]
fn the_gnu_parallel_recipe_merges_to_the_unsharded_map_and_a_killed_shard_is_named() {
    assert!(
        Command::new("parallel").arg("--version").output().is_ok(),
        "GNU parallel is not installed: apt-get install parallel (scripts/test.sh does)"
    );
    let dir = folder("parallel");
    let cli = env!("CARGO_BIN_EXE_fracride-cli");
    // A random-road map (about 0.2 ms a pixel), so that a shard runs long enough to be killed.
    let spec = "--road random --road-class C --metric awz-rms \
                --x alpha:0.1:1:100 --y h2=h4:500:5000:64 --threads 1";
    let shell = |script: &str| {
        let output = Command::new("sh")
            .arg("-c")
            .arg(script)
            .current_dir(&dir)
            .output()
            .unwrap();
        assert!(
            output.status.success(),
            "{script}: {}",
            String::from_utf8_lossy(&output.stderr)
        );
    };
    shell(&format!("{cli} map {spec} --out whole.csv"));
    // The recipe, as docs/batch.md gives it.
    shell(&format!(
        "parallel {cli} map {spec} --shard {{}}/8 --out part{{}}.csv ::: $(seq 0 7)"
    ));
    shell(&format!("{cli} merge part*.csv --out merged.csv"));
    assert_eq!(text(&dir.join("merged.csv")), text(&dir.join("whole.csv")));

    let merge_parts = || {
        let mut parts: Vec<PathBuf> = (0..8).map(|i| dir.join(format!("part{i}.csv"))).collect();
        parts.retain(|part| part.exists());
        let parts: Vec<&Path> = parts.iter().map(PathBuf::as_path).collect();
        merge(&parts, &[])
    };
    let shard_three = |to_stdout: bool| {
        let mut command = Command::new(cli);
        command
            .arg("map")
            .args(spec.split_whitespace())
            .args(["--shard", "3/8"]);
        let part = dir.join("part3.csv");
        if to_stdout {
            command.stdout(std::fs::File::create(&part).unwrap());
        } else {
            command.arg("--out").arg(&part).stdout(Stdio::null());
        }
        command.spawn().unwrap()
    };

    // Killed mid-way writing --out: no part3.csv is left, and merge names the shard.
    std::fs::remove_file(dir.join("part3.csv")).unwrap();
    let mut job = shard_three(false);
    let temporary = dir.join(format!(".part3.csv.{}.tmp", job.id()));
    wait_for("the temporary file", || temporary.exists());
    job.kill().unwrap();
    assert!(
        job.wait().unwrap().code().is_none(),
        "the shard finished before it was killed"
    );
    assert!(!dir.join("part3.csv").exists());
    std::fs::remove_file(&temporary).unwrap();
    let (code, _, stderr) = merge_parts();
    assert_eq!(code, 2);
    assert!(stderr.contains("missing shards 3 of 0..7"), "{stderr}");

    // Killed mid-way writing to a redirected stdout: the cut file is named as truncated.
    let mut job = shard_three(true);
    let part = dir.join("part3.csv");
    wait_for("the first rows", || {
        std::fs::metadata(&part).is_ok_and(|meta| meta.len() > 0)
    });
    job.kill().unwrap();
    assert!(
        job.wait().unwrap().code().is_none(),
        "the shard finished before it was killed"
    );
    let (code, _, stderr) = merge_parts();
    assert_eq!(code, 2);
    assert!(
        stderr.contains("part3.csv (shard 3/8): truncated after"),
        "{stderr}"
    );

    // Run again, that one shard merges with the rest.
    shell(&format!(
        "parallel {cli} map {spec} --shard {{}}/8 --out part{{}}.csv ::: 3"
    ));
    let (code, merged, stderr) = merge_parts();
    assert_eq!(code, 0, "{stderr}");
    assert_eq!(merged, text(&dir.join("whole.csv")));
}
