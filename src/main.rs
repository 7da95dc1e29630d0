fn main() {
    std::process::exit(smush_viewer::cli::main());
}
