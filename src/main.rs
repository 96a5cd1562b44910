//! The `flexarm` command line: the only part that knows clap and the file system.
//!
//! flexarm defaults                  the full default params as JSON
//! flexarm simulate [--params FILE|-] [--set key=value]... [--format json|csv] [--out FILE]
//! flexarm figures --out DIR         the paper's figure set (Figs 4 to 9) as SVG files
//!
//! Invalid input: a message on stderr, exit code 2, nothing on stdout.

use std::io::{Read, Write};
use std::path::{Path, PathBuf};
use std::process::ExitCode;

use clap::{Parser, Subcommand, ValueEnum};
use flexarm::{simulate, Params};
use serde_json::{Map, Value};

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
    /// Write the paper's figure set (Figs 4 to 9) as SVG files, one per figure.
    Figures {
        /// The folder to write fig4.svg .. fig9.svg into (created if missing).
        #[arg(long, value_name = "DIR")]
        out: PathBuf,
    },
}

#[derive(clap::Args)]
struct SimulateArgs {
    /// JSON params file ("-" reads standard input); missing keys take their defaults.
    #[arg(long, value_name = "FILE|-")]
    params: Option<String>,
    /// Set one parameter, e.g. `--set ks=20` or `--set surface.profile=gaussian`
    /// (the value is read as JSON, else as a string). Repeatable; applied after --params.
    #[arg(long = "set", value_name = "KEY=VALUE")]
    set: Vec<String>,
    /// Output format: JSON with every series, or CSV with one row per time sample.
    #[arg(long, value_enum, default_value_t = Format::Json)]
    format: Format,
    /// Write the output to FILE instead of standard output.
    #[arg(long, value_name = "FILE")]
    out: Option<PathBuf>,
}

#[derive(Clone, Copy, ValueEnum)]
enum Format {
    Json,
    Csv,
}

/// A failure of the command: bad input (exit 2) or an output error (exit 1).
enum Failure {
    Input(String),
    Output(String),
}

fn main() -> ExitCode {
    let cli = Cli::parse();
    let outcome = match cli.command {
        Command::Defaults => serde_json::to_string_pretty(&Params::default())
            .map_err(|e| Failure::Output(e.to_string()))
            .and_then(|text| emit(None, format!("{text}\n").as_bytes())),
        Command::Simulate(args) => run_simulate(&args),
        Command::Figures { out } => write_figures(&out),
    };
    match outcome {
        Ok(()) => ExitCode::SUCCESS,
        Err(Failure::Input(message)) => {
            eprintln!("flexarm: {message}");
            ExitCode::from(2)
        }
        Err(Failure::Output(message)) => {
            eprintln!("flexarm: cannot write the output: {message}");
            ExitCode::from(1)
        }
    }
}

fn run_simulate(args: &SimulateArgs) -> Result<(), Failure> {
    let mut value = match &args.params {
        Some(source) => read_params(source)?,
        None => Value::Object(Map::new()),
    };
    for assignment in &args.set {
        set_key(&mut value, assignment).map_err(Failure::Input)?;
    }
    let params = Params::from_value(value).map_err(|e| Failure::Input(e.to_string()))?;
    let results = simulate(&params).map_err(|e| Failure::Input(e.to_string()))?;
    let bytes = match args.format {
        Format::Json => serde_json::to_vec(&results).map_err(|e| Failure::Output(e.to_string()))?,
        Format::Csv => results.to_csv().into_bytes(),
    };
    emit(args.out.as_ref(), &bytes)
}

/// Simulates every case of the paper's figures and writes one SVG per figure.
fn write_figures(dir: &Path) -> Result<(), Failure> {
    use flexarm::model::presets::{cases_of, FIGURES};
    use flexarm::plot::figures::{draw_figure, figure_size};
    use plotters::prelude::{IntoDrawingArea, SVGBackend};

    std::fs::create_dir_all(dir).map_err(|e| Failure::Output(format!("{}: {e}", dir.display())))?;
    for figure in FIGURES {
        let mut cases = Vec::new();
        for preset in cases_of(figure) {
            let results = simulate(&preset.params()).map_err(|e| Failure::Input(e.to_string()))?;
            cases.push((preset, results));
        }
        let title = match cases.as_slice() {
            [(only, _)] => only.title.to_string(),
            _ => format!(
                "Fig. {}: {}",
                &figure[3..],
                cases.iter().map(|(p, _)| &p.title[7..]).collect::<Vec<_>>().join(", ")
            ),
        };
        let path = dir.join(format!("{figure}.svg"));
        let mut svg = String::new();
        {
            let area = SVGBackend::with_string(&mut svg, figure_size(cases.len())).into_drawing_area();
            draw_figure(&area, &title, &cases).map_err(|e| Failure::Output(e.to_string()))?;
        }
        std::fs::write(&path, svg).map_err(|e| Failure::Output(format!("{}: {e}", path.display())))?;
        println!("{}", path.display());
    }
    Ok(())
}

/// Reads the params JSON from a file, or from standard input for "-".
fn read_params(source: &str) -> Result<Value, Failure> {
    let mut text = String::new();
    if source == "-" {
        std::io::stdin()
            .read_to_string(&mut text)
            .map_err(|e| Failure::Input(format!("--params -: cannot read standard input: {e}")))?;
    } else {
        text = std::fs::read_to_string(source)
            .map_err(|e| Failure::Input(format!("--params {source}: cannot read the file: {e}")))?;
    }
    let value: Value =
        serde_json::from_str(&text).map_err(|e| Failure::Input(format!("--params {source}: not valid JSON: {e}")))?;
    if !value.is_object() {
        return Err(Failure::Input(format!("--params {source}: expected a JSON object of params")));
    }
    Ok(value)
}

/// Applies `key.path=value` to the params object, creating nested objects as needed.
fn set_key(root: &mut Value, assignment: &str) -> Result<(), String> {
    let (key, raw) = assignment
        .split_once('=')
        .ok_or_else(|| format!("--set {assignment}: expected KEY=VALUE, e.g. --set ks=20"))?;
    let value = serde_json::from_str(raw).unwrap_or_else(|_| Value::String(raw.to_string()));
    let parts: Vec<&str> = key.split('.').collect();
    if parts.iter().any(|p| p.is_empty()) {
        return Err(format!("--set {assignment}: the key `{key}` has an empty part"));
    }
    let mut node = root;
    for (depth, part) in parts.iter().enumerate() {
        let Value::Object(map) = node else {
            return Err(format!("--set {assignment}: `{}` is not an object of params", parts[..depth].join(".")));
        };
        if depth + 1 == parts.len() {
            map.insert(part.to_string(), value);
            return Ok(());
        }
        node = map.entry(part.to_string()).or_insert_with(|| Value::Object(Map::new()));
    }
    Ok(())
}

/// Writes the bytes to the file, or to standard output.
fn emit(out: Option<&PathBuf>, bytes: &[u8]) -> Result<(), Failure> {
    match out {
        Some(path) => std::fs::write(path, bytes).map_err(|e| Failure::Output(format!("{}: {e}", path.display()))),
        None => {
            let mut stdout = std::io::stdout().lock();
            stdout.write_all(bytes).and_then(|()| stdout.flush()).map_err(|e| Failure::Output(e.to_string()))
        }
    }
}
