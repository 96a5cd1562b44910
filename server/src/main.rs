//! `flexarm-server DIR [PORT]`: serves the page's files in DIR on 127.0.0.1 (a free
//! port if none is given) until it is stopped, after printing its URL. The server
//! tests run it as a child process with a lowered open-file limit.

use std::io::Write;
use std::process::ExitCode;

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let (root, port) = match args.as_slice() {
        [root] => (root, Ok(0)),
        [root, port] => (root, port.parse::<u16>()),
        _ => {
            eprintln!("usage: flexarm-server DIR [PORT]");
            return ExitCode::from(2);
        }
    };
    let Ok(port) = port else {
        eprintln!("flexarm-server: the port must be a number from 0 to 65535");
        return ExitCode::from(2);
    };
    match flexarm_server::StaticServer::start(root, port) {
        Ok(server) => {
            let mut stdout = std::io::stdout();
            // Nobody reading the URL is no reason to stop serving.
            let _ = writeln!(stdout, "{}", server.url()).and_then(|()| stdout.flush());
            server.wait();
            ExitCode::SUCCESS
        }
        Err(error) => {
            eprintln!("flexarm-server: {root}: {error}");
            ExitCode::FAILURE
        }
    }
}
