//! The `flexarm` command line: the only part that knows clap, the file system and
//! the terminal.
//!
//! flexarm defaults                  the full default params as JSON
//! flexarm simulate [--params FILE|-] [--set key=value]... [--format json|csv] [--out FILE]
//! flexarm sweep --param KEY --from A --to B --n N [--log] [--params FILE|-] [--set k=v]...
//!               [--format csv|json] [--out FILE]
//! flexarm figures --out DIR         the paper's figure set (Figs 4 to 9) as SVG files
//!
//! Invalid input: a message on stderr, exit code 2, nothing on stdout. An output that
//! cannot be written: a message, exit code 1.

use std::io::{BufWriter, IsTerminal, Read, Write};
use std::path::{Path, PathBuf};
use std::process::ExitCode;
use std::time::{Duration, Instant};

use clap::error::ErrorKind;
use clap::{Parser, Subcommand, ValueEnum};
use flexarm::input::{params_of, params_value, MAX_PARAMS_BYTES};
use flexarm::model::sweep::{sweep_csv, sweep_values, sweep_with_progress, SweepRequest};
use flexarm::{simulate, Params};
use serde_json::Value;

/// Inverse dynamics of a rigid-flexible two-link arm pressing on a rotating parabolic surface.
#[derive(Parser)]
#[command(name = "flexarm", version, about)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// Print the full default params as JSON.
    Defaults,
    /// Run one simulation and print its results.
    Simulate(SimulateArgs),
    /// Run one simulation per value of a numeric parameter and print a row of figures for each.
    Sweep(SweepArgs),
    /// Write the paper's figure set (Figs 4 to 9) as SVG files, one per figure.
    Figures {
        /// The folder to write fig4.svg .. fig9.svg into (created if missing).
        #[arg(long, value_name = "DIR")]
        out: PathBuf,
    },
}

/// Where the params come from.
#[derive(clap::Args)]
struct ParamsArgs {
    /// JSON params file ("-" reads standard input), at most 1 MB; missing keys take their defaults.
    #[arg(long, value_name = "FILE|-")]
    params: Option<String>,
    /// Set one parameter, e.g. `--set ks=20`, `--set surface.profile=gaussian` or
    /// `--set surface.pivot[0]=1` (the value is read as JSON, else as text). Repeatable;
    /// applied after --params.
    #[arg(long = "set", value_name = "KEY=VALUE")]
    set: Vec<String>,
}

#[derive(clap::Args)]
struct SimulateArgs {
    #[command(flatten)]
    input: ParamsArgs,
    /// Output format: JSON with every series, or CSV with one row per time sample.
    #[arg(long, value_enum, default_value_t = Format::Json)]
    format: Format,
    /// Write the output to FILE instead of standard output (`-`: standard output).
    #[arg(long, value_name = "FILE")]
    out: Option<PathBuf>,
}

#[derive(clap::Args)]
struct SweepArgs {
    /// The numeric parameter to sweep, a dotted key (e.g. ks, surface.a, surface.pivot[0]).
    #[arg(long, value_name = "KEY")]
    param: String,
    /// First value.
    #[arg(long, value_name = "A", allow_hyphen_values = true)]
    from: f64,
    /// Last value.
    #[arg(long, value_name = "B", allow_hyphen_values = true)]
    to: f64,
    /// Number of values, both ends included (2 to 1001).
    #[arg(long, value_name = "N")]
    n: usize,
    /// Space the values logarithmically (A and B above 0).
    #[arg(long)]
    log: bool,
    #[command(flatten)]
    input: ParamsArgs,
    /// Output format: CSV (a header and one line per value) or JSON (an array of rows).
    #[arg(long, value_enum, default_value_t = SweepFormat::Csv)]
    format: SweepFormat,
    /// Write the output to FILE instead of standard output (`-`: standard output).
    #[arg(long, value_name = "FILE")]
    out: Option<PathBuf>,
}

#[derive(Clone, Copy, ValueEnum)]
enum Format {
    Json,
    Csv,
}

#[derive(Clone, Copy, ValueEnum)]
enum SweepFormat {
    Csv,
    Json,
}

/// A failure of the command: bad input (exit 2) or an output error (exit 1).
enum Failure {
    Input(String),
    Output(String),
}

fn main() -> ExitCode {
    let cli = match Cli::try_parse() {
        Ok(cli) => cli,
        // --help and --version go to standard output, whose errors are errors here too.
        Err(e) if matches!(e.kind(), ErrorKind::DisplayHelp | ErrorKind::DisplayVersion) => {
            return match write_output(None, |w| w.write_all(e.render().to_string().as_bytes())) {
                Ok(()) => ExitCode::SUCCESS,
                Err(Failure::Output(message) | Failure::Input(message)) => {
                    report(&format!("flexarm: cannot write the output: {message}"));
                    ExitCode::from(1)
                }
            };
        }
        Err(e) => {
            let _ = e.print();
            return ExitCode::from(2);
        }
    };
    let outcome = match cli.command {
        Command::Defaults => write_output(None, |w| {
            serde_json::to_writer_pretty(&mut *w, &Params::default())?;
            w.write_all(b"\n")
        }),
        Command::Simulate(args) => run_simulate(&args),
        Command::Sweep(args) => run_sweep(&args),
        Command::Figures { out } => write_figures(&out),
    };
    match outcome {
        Ok(()) => ExitCode::SUCCESS,
        Err(Failure::Input(message)) => {
            report(&format!("flexarm: {message}"));
            ExitCode::from(2)
        }
        Err(Failure::Output(message)) => {
            report(&format!("flexarm: cannot write the output: {message}"));
            ExitCode::from(1)
        }
    }
}

/// A line on standard error, with control characters shown as escapes (a value quoted
/// from the input must not drive the terminal); if even that cannot be written, the
/// exit code still tells.
fn report(line: &str) {
    let _ = writeln!(std::io::stderr().lock(), "{}", printable(line));
}

/// `text` with every control character but the line break and tab as `\u{..}`.
fn printable(text: &str) -> String {
    text.chars()
        .map(|c| if c.is_control() && c != '\n' && c != '\t' { c.escape_unicode().to_string() } else { c.to_string() })
        .collect()
}

/// The params of `--params` and `--set`.
fn read_input(args: &ParamsArgs) -> Result<Params, Failure> {
    let base = match &args.params {
        Some(source) => Some(read_params(source)?),
        None => None,
    };
    params_of(base, &args.set).map_err(Failure::Input)
}

/// Reads at most 1 MB of params JSON from a file, or from standard input for "-".
fn read_params(source: &str) -> Result<Value, Failure> {
    let limit = MAX_PARAMS_BYTES as u64 + 1;
    let mut bytes = Vec::new();
    let read = if source == "-" {
        std::io::stdin().lock().take(limit).read_to_end(&mut bytes)
    } else {
        std::fs::File::open(source).and_then(|f| f.take(limit).read_to_end(&mut bytes))
    };
    let shown = flexarm::model::choice::cut(source);
    read.map_err(|e| Failure::Input(format!("--params {shown}: cannot read it: {e}")))?;
    if bytes.len() > MAX_PARAMS_BYTES {
        return Err(Failure::Input(format!(
            "--params {shown}: more than {MAX_PARAMS_BYTES} bytes (1 MB); params take well under 1 KB"
        )));
    }
    let text = String::from_utf8(bytes).map_err(|_| Failure::Input(format!("--params {shown}: not UTF-8 text")))?;
    params_value(&shown, &text).map_err(Failure::Input)
}

fn run_simulate(args: &SimulateArgs) -> Result<(), Failure> {
    let params = read_input(&args.input)?;
    let results = simulate(&params).map_err(|e| Failure::Input(e.to_string()))?;
    write_output(args.out.as_deref(), |w| match args.format {
        Format::Json => serde_json::to_writer(w, &results).map_err(std::io::Error::from),
        Format::Csv => results.write_csv(w),
    })
}

fn run_sweep(args: &SweepArgs) -> Result<(), Failure> {
    let req = SweepRequest { key: args.param.clone(), from: args.from, to: args.to, n: args.n, log: args.log };
    // The request is checked before anything runs.
    sweep_values(&req).map_err(|e| Failure::Input(format!("sweep --{e}")))?;
    let base = read_input(&args.input)?;
    let bar = Progress::new(args.n);
    let rows = sweep_with_progress(&base, &req, || bar.tick()).map_err(|e| Failure::Input(format!("sweep --{e}")))?;
    bar.finish();
    write_output(args.out.as_deref(), |w| match args.format {
        SweepFormat::Csv => w.write_all(sweep_csv(&rows).as_bytes()),
        SweepFormat::Json => {
            serde_json::to_writer(&mut *w, &rows)?;
            w.write_all(b"\n")
        }
    })
}

/// A progress bar on standard error, shown only on a terminal and only once the
/// sweep has run for half a second.
struct Progress {
    bar: indicatif::ProgressBar,
    start: Instant,
    terminal: bool,
    shown: std::sync::atomic::AtomicBool,
}

impl Progress {
    fn new(total: usize) -> Self {
        let bar = indicatif::ProgressBar::hidden();
        bar.set_length(total as u64);
        if let Ok(style) = indicatif::ProgressStyle::with_template("{bar:40} {pos}/{len} runs, {eta} left") {
            bar.set_style(style);
        }
        Progress { bar, start: Instant::now(), terminal: std::io::stderr().is_terminal(), shown: false.into() }
    }

    fn tick(&self) {
        use std::sync::atomic::Ordering;
        if self.terminal
            && self.start.elapsed() > Duration::from_millis(500)
            && !self.shown.swap(true, Ordering::Relaxed)
        {
            self.bar.set_draw_target(indicatif::ProgressDrawTarget::stderr());
        }
        self.bar.inc(1);
    }

    fn finish(&self) {
        self.bar.finish_and_clear();
    }
}

/// Runs `write` on a buffered standard output or file; any failure is an output error.
fn write_output(out: Option<&Path>, write: impl FnOnce(&mut dyn Write) -> std::io::Result<()>) -> Result<(), Failure> {
    // `--out -` is standard output, as `--params -` is standard input.
    let out = out.filter(|path| path.as_os_str() != "-");
    let named = |e: std::io::Error| match out {
        Some(path) => Failure::Output(format!("{}: {e}", path.display())),
        None => Failure::Output(format!("standard output: {e}")),
    };
    match out {
        Some(path) => {
            let file = std::fs::File::create(path).map_err(named)?;
            let mut w = BufWriter::with_capacity(1 << 16, file);
            write(&mut w).and_then(|()| w.flush()).map_err(named)?;
            let file = w.into_inner().map_err(|e| named(e.into_error()))?;
            // A regular file is synced so that a failure to store it is reported; a
            // device, pipe or FIFO (/dev/null, /dev/stdout) cannot be and need not be.
            if file.metadata().map_err(named)?.is_file() {
                file.sync_all().map_err(named)?;
            }
            Ok(())
        }
        None => {
            let mut w = BufWriter::with_capacity(1 << 16, raw_stdout().map_err(named)?);
            write(&mut w).and_then(|()| w.flush()).map_err(named)
        }
    }
}

/// Standard output without the standard library's line buffer, which would search
/// every chunk of megabytes of numbers for its last line break.
#[cfg(unix)]
fn raw_stdout() -> std::io::Result<Box<dyn Write>> {
    use std::os::fd::AsFd;
    Ok(Box::new(std::fs::File::from(std::io::stdout().as_fd().try_clone_to_owned()?)))
}

/// Standard output, line-buffered as the standard library keeps it.
#[cfg(not(unix))]
fn raw_stdout() -> std::io::Result<Box<dyn Write>> {
    Ok(Box::new(std::io::stdout().lock()))
}

/// Simulates every case of the paper's figures and writes one SVG per figure,
/// printing each file's path.
fn write_figures(dir: &Path) -> Result<(), Failure> {
    use flexarm::model::presets::{cases_of, figure_id, figure_title, FIGURES};
    use flexarm::plot::figures::{draw_figure, figure_size};
    use plotters::prelude::{IntoDrawingArea, SVGBackend};

    std::fs::create_dir_all(dir).map_err(|e| Failure::Output(format!("{}: {e}", dir.display())))?;
    let mut listing = Vec::new();
    for figure in FIGURES {
        let mut cases = Vec::new();
        for preset in cases_of(figure) {
            let results = simulate(&preset.params()).map_err(|e| Failure::Input(e.to_string()))?;
            cases.push((preset, results));
        }
        let path = dir.join(format!("{}.svg", figure_id(figure)));
        let mut svg = String::new();
        {
            let area = SVGBackend::with_string(&mut svg, figure_size(cases.len())).into_drawing_area();
            draw_figure(&area, &figure_title(figure), &cases).map_err(|e| Failure::Output(e.to_string()))?;
        }
        std::fs::write(&path, svg).map_err(|e| Failure::Output(format!("{}: {e}", path.display())))?;
        listing.push(path.display().to_string());
    }
    write_output(None, |w| listing.iter().try_for_each(|line| writeln!(w, "{line}")))
}
