//! The results file: a header line, then one JSON row per run, appended and flushed as runs finish.
//!
//! A file cut mid-line (a runner killed while writing) is repaired by dropping the partial last
//! line; a file that does not start with our header is refused; a lock file next to it keeps two
//! runners from appending to the same file.

use std::fs::{File, OpenOptions};
use std::io::{BufRead, BufReader, Read, Seek, SeekFrom, Write};
use std::path::{Path, PathBuf};

use anyhow::{Context, Result, bail};

use crate::row::{FORMAT, Header, Row, VERSION};

/// A results file read into memory.
#[derive(Clone, Debug)]
pub struct Results {
    /// The header (the first one, when shards were concatenated).
    pub header: Header,
    /// The rows, in file order.
    pub rows: Vec<Row>,
    /// Bytes of a partial last line that were ignored (or removed, when repairing).
    pub partial_bytes: usize,
}

/// Reads a results file without changing it; a partial last line is ignored and counted.
///
/// Several header lines are accepted (shards concatenated with `cat`) as long as they agree on the seed.
pub fn read(path: &Path) -> Result<Results> {
    let mut text = String::new();
    File::open(path)
        .and_then(|mut f| f.read_to_string(&mut text))
        .with_context(|| format!("cannot read results file {}", path.display()))?;
    parse(&text, path)
}

fn parse(text: &str, path: &Path) -> Result<Results> {
    let complete = text.rfind('\n').map_or(0, |i| i + 1);
    let partial_bytes = text.len() - complete;
    let mut header: Option<Header> = None;
    let mut rows = Vec::new();
    for (i, line) in text[..complete].lines().enumerate() {
        let at = format!("{}:{}", path.display(), i + 1);
        if line.trim().is_empty() {
            continue;
        }
        if line.contains("\"format\"") {
            let h = parse_header(line, &at)?;
            match &header {
                Some(first) if first.seed != h.seed => bail!(
                    "{at}: this part of the file was run with master seed {}, the first part with {}; \
                     results of different experiments cannot be mixed",
                    h.seed,
                    first.seed
                ),
                Some(_) => {}
                None => header = Some(h),
            }
            continue;
        }
        if header.is_none() {
            bail!("{at}: not a rhea results file (it does not start with a {{\"format\":\"{FORMAT}\",...}} header)");
        }
        let row: Row = serde_json::from_str(line).with_context(|| format!("{at}: not a results row"))?;
        rows.push(row);
    }
    let Some(header) = header else {
        if complete == 0 && partial_bytes > 0 && !text.trim_start().starts_with('{') {
            bail!("{}: not a rhea results file", path.display());
        }
        bail!("{}: empty results file (no header line)", path.display());
    };
    Ok(Results { header, rows, partial_bytes })
}

fn parse_header(line: &str, at: &str) -> Result<Header> {
    let h: Header =
        serde_json::from_str(line).map_err(|_| anyhow::anyhow!("{at}: not a rhea results file (bad header line)"))?;
    if h.format != FORMAT {
        bail!("{at}: not a rhea results file (format `{}`, expected `{FORMAT}`)", h.format);
    }
    if h.version != VERSION {
        bail!("{at}: results format version {} is not supported (this build reads version {VERSION})", h.version);
    }
    Ok(h)
}

/// A results file open for appending, holding its lock.
pub struct Appender {
    file: File,
    _lock: Lock,
}

impl Appender {
    /// Appends one row and flushes it, so a crash loses at most the line being written.
    pub fn append(&mut self, row: &Row) -> Result<()> {
        let mut line = serde_json::to_string(row)?;
        line.push('\n');
        self.file.write_all(line.as_bytes())?;
        self.file.flush()?;
        Ok(())
    }
}

/// Opens `path` for appending runs of the experiment `header` describes.
///
/// A missing or empty file is created with the header. An existing file is only continued with
/// `resume` (otherwise it is an error, so a finished study is never mixed with a new one by accident);
/// its rows are returned so the caller can skip their keys. A partial last line is truncated away.
pub fn open_append(path: &Path, header: &Header, resume: bool) -> Result<(Appender, Vec<Row>)> {
    if let Some(dir) = path.parent().filter(|d| !d.as_os_str().is_empty()) {
        std::fs::create_dir_all(dir).with_context(|| format!("cannot create folder {}", dir.display()))?;
    }
    let lock = Lock::acquire(path)?;
    let mut file = OpenOptions::new()
        .read(true)
        .append(true)
        .create(true)
        .open(path)
        .with_context(|| format!("cannot open results file {}", path.display()))?;
    let mut text = String::new();
    file.read_to_string(&mut text).with_context(|| format!("cannot read results file {}", path.display()))?;
    let existing = if text.trim().is_empty() {
        file.set_len(0)?;
        write_header(&mut file, header)?;
        Vec::new()
    } else {
        let results = match parse(&text, path) {
            Ok(r) => r,
            // Killed before the header line was complete: nothing of value is in the file.
            Err(_) if !text.contains('\n') && text.starts_with("{\"format\"") => {
                file.set_len(0)?;
                write_header(&mut file, header)?;
                return Ok((Appender { file, _lock: lock }, Vec::new()));
            }
            Err(e) => return Err(e),
        };
        if results.header.seed != header.seed {
            bail!(
                "{} was run with master seed {}, this experiment has seed {}; choose another output file",
                path.display(),
                results.header.seed,
                header.seed
            );
        }
        if results.header.experiment != header.experiment {
            bail!(
                "{} holds runs of experiment `{}`, not `{}`; choose another output file",
                path.display(),
                results.header.experiment,
                header.experiment
            );
        }
        if !resume {
            bail!(
                "{} already holds {} runs; pass --resume to continue it, or choose another output file",
                path.display(),
                results.rows.len()
            );
        }
        if results.partial_bytes > 0 {
            let keep = (text.len() - results.partial_bytes) as u64;
            file.set_len(keep)?;
            file.seek(SeekFrom::End(0))?;
            eprintln!(
                "rhea: {}: removed a partial last line ({} bytes) left by an interrupted run",
                path.display(),
                results.partial_bytes
            );
        }
        results.rows
    };
    Ok((Appender { file, _lock: lock }, existing))
}

fn write_header(file: &mut File, header: &Header) -> Result<()> {
    let mut line = serde_json::to_string(header)?;
    line.push('\n');
    file.write_all(line.as_bytes())?;
    file.flush()?;
    Ok(())
}

/// Writes `rows` under `header` to a new file at `path` (replacing it atomically via a temporary file).
pub fn write_all(path: &Path, header: &Header, rows: &[Row]) -> Result<()> {
    if let Some(dir) = path.parent().filter(|d| !d.as_os_str().is_empty()) {
        std::fs::create_dir_all(dir).with_context(|| format!("cannot create folder {}", dir.display()))?;
    }
    let tmp = with_suffix(path, ".tmp");
    {
        let mut f =
            std::io::BufWriter::new(File::create(&tmp).with_context(|| format!("cannot create {}", tmp.display()))?);
        writeln!(f, "{}", serde_json::to_string(header)?)?;
        for r in rows {
            writeln!(f, "{}", serde_json::to_string(r)?)?;
        }
        f.flush()?;
    }
    std::fs::rename(&tmp, path).with_context(|| format!("cannot write {}", path.display()))?;
    Ok(())
}

/// `path` with `suffix` appended to its file name.
fn with_suffix(path: &Path, suffix: &str) -> PathBuf {
    let mut s = path.as_os_str().to_owned();
    s.push(suffix);
    PathBuf::from(s)
}

/// The lock on a results file: `<file>.lock` holding the runner's process id, removed on drop.
///
/// A lock left by a runner that was killed is taken over when its process no longer exists
/// (checked through `/proc`, so on systems without it a stale lock must be deleted by hand).
struct Lock {
    path: PathBuf,
}

impl Lock {
    fn acquire(results: &Path) -> Result<Lock> {
        let path = with_suffix(results, ".lock");
        for _ in 0..2 {
            match OpenOptions::new().write(true).create_new(true).open(&path) {
                Ok(mut f) => {
                    writeln!(f, "{}", std::process::id())?;
                    return Ok(Lock { path });
                }
                Err(e) if e.kind() == std::io::ErrorKind::AlreadyExists => {
                    let pid = read_pid(&path);
                    if pid.is_some_and(|p| p != std::process::id() && !process_alive(p))
                        || pid.is_none() && stale_empty(&path)
                    {
                        let _ = std::fs::remove_file(&path);
                        continue;
                    }
                    bail!(
                        "{} is in use by another runner (process {}, lock file {}); \
                         if no runner is alive, delete the lock file",
                        results.display(),
                        pid.map_or_else(|| "unknown".to_string(), |p| p.to_string()),
                        path.display()
                    );
                }
                Err(e) => return Err(e).with_context(|| format!("cannot create lock file {}", path.display())),
            }
        }
        bail!("cannot take the lock file {}", path.display())
    }
}

impl Drop for Lock {
    fn drop(&mut self) {
        let _ = std::fs::remove_file(&self.path);
    }
}

fn read_pid(path: &Path) -> Option<u32> {
    let f = File::open(path).ok()?;
    let mut line = String::new();
    BufReader::new(f).read_line(&mut line).ok()?;
    line.trim().parse().ok()
}

// A lock file with no pid was cut before its creator wrote one; after a grace period it is stale.
fn stale_empty(path: &Path) -> bool {
    std::fs::metadata(path)
        .and_then(|m| m.modified())
        .ok()
        .and_then(|t| t.elapsed().ok())
        .is_some_and(|age| age.as_secs() > 10)
}

fn process_alive(pid: u32) -> bool {
    let proc = Path::new("/proc");
    if !proc.join("self").exists() {
        // Without /proc we cannot tell; assume the holder is alive.
        return true;
    }
    proc.join(pid.to_string()).exists()
}

#[cfg(test)]
mod tests {
    use super::*;
    use rhea_core::Outcome;

    fn row(key: &str) -> Row {
        Row {
            key: key.into(),
            agent: "A".into(),
            config: "P=1,L=2".into(),
            population: Some(1),
            length: Some(2),
            budget: 10,
            game: "g".into(),
            level: 0,
            rep: 0,
            seed: 1,
            outcome: Outcome::Win,
            score: 1.0,
            ticks: 3,
            fm_calls: 4,
            decisions: 3,
            time_ms: 0.5,
            error: None,
        }
    }

    #[test]
    fn append_resume_and_repair() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("sub/r.jsonl");
        let h = Header::new("e", 7);
        {
            let (mut a, old) = open_append(&path, &h, false).unwrap();
            assert!(old.is_empty());
            a.append(&row("k1")).unwrap();
            a.append(&row("k2")).unwrap();
            // A second runner is refused while the first holds the lock.
            let err = open_append(&path, &h, true).err().unwrap().to_string();
            assert!(err.contains("in use by another runner"), "{err}");
        }
        // Without --resume an existing file is an error; a different seed always is.
        assert!(open_append(&path, &h, false).err().unwrap().to_string().contains("--resume"));
        assert!(open_append(&path, &Header::new("e", 8), true).err().unwrap().to_string().contains("seed"));
        assert!(
            open_append(&path, &Header::new("other", 7), true).err().unwrap().to_string().contains("experiment `e`")
        );
        // Simulate a crash mid-line.
        let mut f = OpenOptions::new().append(true).open(&path).unwrap();
        f.write_all(b"{\"key\":\"k3\",\"age").unwrap();
        drop(f);
        assert_eq!(read(&path).unwrap().partial_bytes, 16);
        let (mut a, old) = open_append(&path, &h, true).unwrap();
        assert_eq!(old.iter().map(|r| r.key.as_str()).collect::<Vec<_>>(), ["k1", "k2"]);
        a.append(&row("k3")).unwrap();
        drop(a);
        let r = read(&path).unwrap();
        assert_eq!(r.rows.len(), 3);
        assert_eq!(r.partial_bytes, 0);
        assert!(!with_suffix(&path, ".lock").exists());
    }

    #[test]
    fn stale_lock_is_taken_over() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("r.jsonl");
        // No process has pid u32::MAX - 1 (Linux caps pids far below).
        std::fs::write(with_suffix(&path, ".lock"), format!("{}\n", u32::MAX - 1)).unwrap();
        assert!(open_append(&path, &Header::new("e", 1), false).is_ok());
    }

    #[test]
    fn foreign_files_are_refused() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("notes.txt");
        std::fs::write(&path, "shopping list\neggs\n").unwrap();
        let err = open_append(&path, &Header::new("e", 1), true).err().unwrap().to_string();
        assert!(err.contains("not a rhea results file"), "{err}");
        std::fs::write(&path, "{\"format\":\"other\",\"version\":1,\"experiment\":\"x\",\"seed\":1}\n").unwrap();
        let err = read(&path).unwrap_err().to_string();
        assert!(err.contains("not a rhea results file"), "{err}");
        // Shards concatenated with different seeds are refused.
        let h1 = serde_json::to_string(&Header::new("e", 1)).unwrap();
        let h2 = serde_json::to_string(&Header::new("e", 2)).unwrap();
        std::fs::write(&path, format!("{h1}\n{h2}\n")).unwrap();
        assert!(read(&path).unwrap_err().to_string().contains("master seed"));
    }
}
