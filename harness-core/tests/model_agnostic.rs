//! The generic library knows no model: none of the seat-harvester FMU's variable names (read
//! from the workspace's `modelDescription.xml`) and none of the paper's numbers appear in
//! its sources.

use std::path::{Path, PathBuf};

fn sources(folder: &Path, files: &mut Vec<PathBuf>) {
    for entry in std::fs::read_dir(folder).unwrap() {
        let path = entry.unwrap().path();
        if path.is_dir() {
            sources(&path, files);
        } else if path.extension().is_some_and(|extension| extension == "rs") {
            files.push(path);
        }
    }
}

/// The variable names of the seat FMU, but for the independent variable `time`, which
/// every FMU has.
fn seat_variable_names() -> Vec<String> {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("../modelDescription.xml");
    let xml = std::fs::read_to_string(&path).expect("the workspace's modelDescription.xml");
    xml.match_indices("<ScalarVariable name=\"")
        .map(|(start, pattern)| {
            let rest = &xml[start + pattern.len()..];
            rest[..rest.find('"').unwrap()].to_string()
        })
        .filter(|name| name != "time")
        .collect()
}

fn is_word_character(character: char) -> bool {
    character.is_alphanumeric() || character == '_'
}

/// Whether `word` occurs in `text` as a whole word.
fn contains_word(text: &str, word: &str) -> bool {
    text.match_indices(word).any(|(start, _)| {
        let before = text[..start].chars().next_back();
        let after = text[start + word.len()..].chars().next();
        !before.is_some_and(is_word_character) && !after.is_some_and(is_word_character)
    })
}

#[test]
fn the_library_contains_no_name_or_number_of_the_seat_model() {
    let mut files = Vec::new();
    sources(
        &Path::new(env!("CARGO_MANIFEST_DIR")).join("src"),
        &mut files,
    );
    let names = seat_variable_names();
    assert!(names.len() > 30, "{names:?}");
    let forbidden_text = [
        "SeatHarvester",
        "seat_harvester",
        "harvester",
        "onion",
        "0.2726",
        "18726",
        "19940",
        "40.05",
        "2.48",
        "Table II",
        "Table III",
    ];
    let mut found = Vec::new();
    for file in &files {
        let text = std::fs::read_to_string(file).unwrap();
        // The seat model's gravity parameter is named g, which is also a unit of
        // acceleration that vibration meters export (and the record import converts).
        let units_of_the_field = ["g"];
        for name in names
            .iter()
            .filter(|name| !units_of_the_field.contains(&name.as_str()))
        {
            // Names of three or more characters as words, but for those that are also
            // ordinary words of the field (a GA's seed, a model, an integration time τ);
            // those and the short ones as quoted strings.
            let ordinary = ["model", "seed", "tau", "lambda"].contains(&name.as_str());
            let hit = if name.chars().count() >= 3 && !ordinary {
                contains_word(&text, name)
            } else {
                text.contains(&format!("\"{name}\""))
            };
            if hit {
                found.push(format!("{}: variable {name}", file.display()));
            }
        }
        for needle in forbidden_text {
            if text.contains(needle) {
                found.push(format!("{}: {needle}", file.display()));
            }
        }
    }
    assert!(
        found.is_empty(),
        "model-specific text in the generic library:\n{}",
        found.join("\n")
    );
}

#[test]
fn whole_words_are_told_from_parts() {
    assert!(contains_word("let seat_travel = 1;", "seat_travel"));
    assert!(!contains_word("let seat_travel_limit = 1;", "seat_travel"));
    assert!(!contains_word("frame", "frame_velocity"));
}
