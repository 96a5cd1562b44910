//! Runs the default simulation many times, for a profiler (`valgrind --tool=callgrind`).
fn main() {
    let p = flexarm::Params::default();
    let runs: usize = std::env::args().nth(1).and_then(|a| a.parse().ok()).unwrap_or(20);
    for _ in 0..runs {
        std::hint::black_box(flexarm::simulate(&p).unwrap());
    }
}
