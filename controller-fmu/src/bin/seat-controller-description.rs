//! Prints the controller's `modelDescription.xml` (FMI 3.0's with `--fmi3`; used by
//! `cargo xtask pack`).

fn main() {
    if std::env::args().any(|argument| argument == "--fmi3") {
        print!("{}", seat_controller::model_description_fmi3());
    } else {
        print!("{}", seat_controller::model_description());
    }
}
