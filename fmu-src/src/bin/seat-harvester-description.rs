//! Prints the seat model's `modelDescription.xml`, or with `--variable-table` its variable
//! table as Markdown (used by `cargo xtask`).

fn main() {
    if std::env::args().any(|argument| argument == "--variable-table") {
        print!("{}", seat_harvester::variables::markdown_table());
    } else {
        print!("{}", seat_harvester::model_description::generate());
    }
}
