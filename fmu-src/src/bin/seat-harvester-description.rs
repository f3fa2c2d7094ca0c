//! Prints the seat model's `modelDescription.xml` (FMI 3.0's with `--fmi3`), or with
//! `--variable-table` its variable table as Markdown (used by `cargo xtask`).

fn main() {
    if std::env::args().any(|argument| argument == "--variable-table") {
        print!("{}", seat_harvester::variables::markdown_table());
    } else if std::env::args().any(|argument| argument == "--fmi3") {
        print!("{}", seat_harvester::model_description::generate_fmi3());
    } else {
        print!("{}", seat_harvester::model_description::generate());
    }
}
