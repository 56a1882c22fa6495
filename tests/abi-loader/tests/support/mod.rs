//! What the loader's tests share: the packaged FMU unpacked, child processes run with a time
//! limit, and the Windows build of the loader run under Wine.

#![allow(dead_code)]

use std::io::Read;
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

/// The packaged FMI 2.0 FMU, relative to the target directory.
pub const FMI2_FMU: &str = "fmu/TowedSystem.fmu";

pub fn workspace() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../..")
}

pub fn target_dir() -> PathBuf {
    std::env::var_os("CARGO_TARGET_DIR")
        .map(PathBuf::from)
        .unwrap_or_else(|| workspace().join("target"))
}

/// The packaged FMI 2.0 FMU unpacked into a directory of its own (named for `purpose`).
pub struct Unpacked {
    pub dir: PathBuf,
}

impl Unpacked {
    pub fn new(purpose: &str) -> Unpacked {
        let dir = target_dir()
            .join("abi-loader-tests")
            .join(format!("{purpose}-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        std::fs::create_dir_all(&dir).expect("create the unpack directory");
        let path = target_dir().join(FMI2_FMU);
        let file = std::fs::File::open(&path)
            .unwrap_or_else(|e| panic!("{}: {e}; run `cargo xtask fmu` first", path.display()));
        zip::ZipArchive::new(file)
            .expect("the FMU is a zip archive")
            .extract(&dir)
            .expect("unpack the FMU");
        Unpacked { dir }
    }

    pub fn linux64(&self) -> PathBuf {
        self.dir.join("binaries/linux64/TowedSystem.so")
    }

    pub fn win64(&self) -> PathBuf {
        self.dir.join("binaries/win64/TowedSystem.dll")
    }

    fn resources(&self) -> PathBuf {
        std::fs::canonicalize(self.dir.join("resources")).expect("resources")
    }

    /// `fmuResourceLocation` for a Linux process.
    pub fn location(&self) -> String {
        format!("file://{}", self.resources().display())
    }

    /// `fmuResourceLocation` for a Windows process under Wine.
    pub fn windows_location(&self) -> String {
        format!(
            "file:///{}",
            windows_path(&self.resources()).replace('\\', "/")
        )
    }

    /// Removes the directory (call at the end of a test that passed: a failed one keeps it,
    /// for a look at what ran).
    pub fn remove(self) {
        let _ = std::fs::remove_dir_all(&self.dir);
    }
}

/// What a child process gave.
pub struct Finished {
    pub success: bool,
    pub stdout: String,
    pub stderr: String,
    pub shown: String,
}

/// Runs `command` to its end within `limit`, killing it past that.
pub fn run_within(command: &mut Command, limit: Duration) -> Finished {
    let shown = format!("{command:?}");
    let mut child = command
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap_or_else(|e| panic!("cannot start {shown}: {e}"));
    let started = Instant::now();
    let mut stdout = child.stdout.take().expect("piped");
    let reader = std::thread::spawn(move || {
        let mut bytes = Vec::new();
        let _ = stdout.read_to_end(&mut bytes);
        String::from_utf8_lossy(&bytes).into_owned()
    });
    let mut stderr = child.stderr.take().expect("piped");
    let error_reader = std::thread::spawn(move || {
        let mut bytes = Vec::new();
        let _ = stderr.read_to_end(&mut bytes);
        String::from_utf8_lossy(&bytes).into_owned()
    });
    let status = loop {
        if let Some(status) = child.try_wait().expect("wait") {
            break status;
        }
        if started.elapsed() > limit {
            let _ = child.kill();
            let _ = child.wait();
            panic!("{shown} took more than {} s", limit.as_secs());
        }
        std::thread::sleep(Duration::from_millis(50));
    };
    Finished {
        success: status.success(),
        stdout: reader.join().expect("reader"),
        stderr: error_reader.join().expect("reader"),
        shown,
    }
}

/// Runs `command` to its end within `limit`, asserting it succeeds; its standard output.
pub fn output_within(command: &mut Command, limit: Duration) -> String {
    let finished = run_within(command, limit);
    assert!(
        finished.success,
        "{} failed:\n{}",
        finished.shown, finished.stderr
    );
    finished.stdout
}

/// The Windows build of the loader (built here, in a target directory of its own, so that the
/// outer `cargo test` holding this one's lock does not block it).
pub fn windows_loader() -> PathBuf {
    let target = "x86_64-pc-windows-gnu";
    let target_dir = target_dir().join("abi-loader-win64");
    let cargo = std::env::var_os("CARGO").unwrap_or_else(|| "cargo".into());
    output_within(
        Command::new(cargo)
            .current_dir(workspace())
            .args([
                "build",
                "--quiet",
                "--package",
                "abi-loader",
                "--bin",
                "abi-loader",
            ])
            .arg(format!("--target={target}"))
            .arg("--target-dir")
            .arg(&target_dir),
        Duration::from_secs(600),
    );
    target_dir.join(target).join("debug/abi-loader.exe")
}

/// Wine's loader: `wine64` on the path, or where Debian's wine64 package puts it.
fn wine() -> PathBuf {
    let on_path = std::env::var_os("PATH").and_then(|paths| {
        std::env::split_paths(&paths)
            .map(|dir| dir.join("wine64"))
            .find(|path| path.exists())
    });
    on_path
        .or_else(|| Some(PathBuf::from("/usr/lib/wine/wine64")).filter(|path| path.exists()))
        .expect("wine64 is missing: install Debian's wine64 (`cargo xtask test` does)")
}

/// `path` as Wine's drive Z: (the Unix root) names it.
pub fn windows_path(path: &Path) -> String {
    let absolute = std::fs::canonicalize(path).expect("existing path");
    format!("Z:{}", absolute.display()).replace('/', "\\")
}

/// The Windows loader copied into `run_dir` with the stand-in for bcryptprimitives.dll next
/// to it; the command that runs it under Wine.
pub fn wine_loader(run_dir: &Path) -> Command {
    std::fs::create_dir_all(run_dir).expect("run directory");
    let exe = run_dir.join("abi-loader.exe");
    if !exe.exists() {
        std::fs::copy(windows_loader(), &exe).expect("copy the loader");
        output_within(
            Command::new("x86_64-w64-mingw32-gcc")
                .args(["-shared", "-O2", "-o"])
                .arg(run_dir.join("bcryptprimitives.dll"))
                .arg(workspace().join("tests/abi-loader/wine/bcryptprimitives.c"))
                .arg("-ladvapi32"),
            Duration::from_secs(120),
        );
    }
    let mut command = Command::new(wine());
    command
        .env("WINEPREFIX", target_dir().join("wine-prefix"))
        .env("WINEDEBUG", "-all")
        // No Mono or Gecko for a console program: the prefix is made without asking.
        .env("WINEDLLOVERRIDES", "mscoree,mshtml=")
        .env_remove("DISPLAY")
        .arg(exe);
    command
}

/// The largest difference of each output between `a` and `b`, relative to max(|value|, 1).
pub fn largest_differences(a: &[[f64; 12]], b: &[[f64; 12]]) -> [f64; 12] {
    assert_eq!(a.len(), b.len(), "steps");
    let mut worst = [0.0_f64; 12];
    for (x, y) in a.iter().zip(b) {
        for (index, (p, q)) in x.iter().zip(y).enumerate() {
            worst[index] = worst[index].max((p - q).abs() / p.abs().max(1.0));
        }
    }
    worst
}

/// The bit patterns of `samples`, for exact comparisons.
pub fn bits(samples: &[[f64; 12]]) -> Vec<[u64; 12]> {
    samples.iter().map(|s| s.map(f64::to_bits)).collect()
}
