//! Prints the controller's `modelDescription.xml` (used by `cargo xtask pack`).

fn main() {
    print!("{}", seat_controller::model_description());
}
