//! The documentation holds to the program:
//!
//! - every `console` block of the README and of the guide (`docs/src/guide/`) is run, and
//!   must print what it shows (trycmd: `...` stands for lines left out, `[..]` for part of a
//!   line), each page in a folder of its own holding the clone's `dist/` and `examples/`;
//! - the generated reference pages (`docs/src/reference/commands.md`, `variables.md`,
//!   `json.md`) equal what the program prints now (`SEAT_UPDATE_DOCS=1` writes them anew);
//! - every link of the README and of the book leads to a file that exists and, where it
//!   names a heading, to a heading of that file; every page of the book is in its summary.

mod common;

use std::collections::BTreeSet;
use std::path::{Path, PathBuf};
use std::process::Command;

use common::{packed_fmu, workspace_root};

/// The pages whose `console` blocks are run.
fn pages_with_examples() -> Vec<PathBuf> {
    let root = workspace_root();
    let mut pages = vec![root.join("README.md")];
    pages.extend(markdown_files(&root.join("docs/src/guide")));
    pages
}

fn markdown_files(folder: &Path) -> Vec<PathBuf> {
    let mut files: Vec<PathBuf> = std::fs::read_dir(folder)
        .unwrap()
        .flatten()
        .map(|entry| entry.path())
        .flat_map(|path| {
            if path.is_dir() {
                markdown_files(&path)
            } else if path.extension().is_some_and(|extension| extension == "md") {
                vec![path]
            } else {
                Vec::new()
            }
        })
        .collect();
    files.sort();
    files
}

#[test]
fn the_commands_shown_print_what_they_show() {
    packed_fmu();
    let root = workspace_root();
    let mut failed = Vec::new();
    for page in pages_with_examples() {
        let text = std::fs::read_to_string(&page).unwrap();
        if !text.contains("```console") {
            continue;
        }
        // A folder of its own: the page's commands write their files there.
        let folder = tempfile::tempdir().unwrap();
        for shared in ["dist", "examples"] {
            std::os::unix::fs::symlink(root.join(shared), folder.path().join(shared)).unwrap();
        }
        std::env::set_current_dir(folder.path()).unwrap();
        let checked = std::panic::catch_unwind(|| {
            trycmd::TestCases::new()
                .register_bin("harness", PathBuf::from(env!("CARGO_BIN_EXE_harness")))
                .case(&page)
                .run();
        });
        if checked.is_err() {
            failed.push(page.display().to_string());
        }
    }
    std::env::set_current_dir(&root).unwrap();
    assert!(
        failed.is_empty(),
        "pages whose commands print something else than they show (see above): {failed:?}"
    );
}

/// `harness ARGUMENTS` as the user sees it.
fn printed(arguments: &[&str]) -> String {
    let output = Command::new(env!("CARGO_BIN_EXE_harness"))
        .current_dir(workspace_root())
        .args(arguments)
        .output()
        .unwrap();
    assert!(
        output.status.success(),
        "{arguments:?}: {}",
        String::from_utf8_lossy(&output.stderr)
    );
    String::from_utf8(output.stdout).unwrap()
}

/// The subcommands `harness --help` lists.
fn subcommands() -> Vec<String> {
    let help = printed(&["--help"]);
    help.split("Commands:")
        .nth(1)
        .unwrap()
        .split("\n\n")
        .next()
        .unwrap()
        .lines()
        .filter_map(|line| line.split_whitespace().next())
        .filter(|name| *name != "help")
        .map(str::to_string)
        .collect()
}

fn commands_page() -> String {
    let mut page = String::from(
        "# Commands\n\nGenerated from the program (`harness/tests/documentation.rs` checks that it \
         is what `harness --help` and each command's `--help` print; `SEAT_UPDATE_DOCS=1 cargo \
         test -p harness --test documentation` writes it anew).\n\n```text\n",
    );
    page.push_str(&printed(&["--help"]));
    page.push_str("```\n");
    for name in subcommands() {
        page.push_str(&format!("\n## `harness {name}`\n\n```text\n"));
        page.push_str(&printed(&[&name, "--help"]));
        page.push_str("```\n");
    }
    page
}

fn variables_page() -> String {
    let mut page = String::from(
        "# The FMUs' variables\n\nGenerated from the packed FMUs' model descriptions, which are \
         generated from the variable tables of `fmu-src/src/variables.rs` and \
         `controller-fmu/src/variables.rs` (`harness/tests/documentation.rs` checks that it is \
         what `harness info` prints; `SEAT_UPDATE_DOCS=1 cargo test -p harness --test \
         documentation` writes it anew). The FMI 3.0 archives declare the same variables, as \
         Float64, Int32 and Enumeration (Int64).\n",
    );
    for (title, archive) in [
        ("SeatHarvester", "dist/SeatHarvester.fmu"),
        ("SeatController", "dist/SeatController.fmu"),
    ] {
        page.push_str(&format!(
            "\n## {title}\n\n`harness info {archive}`:\n\n```text\n"
        ));
        page.push_str(&printed(&["info", archive]));
        page.push_str("```\n");
    }
    page
}

/// The commands whose `--json` answers the JSON page lists, each with the arguments of one
/// run on the example inputs (written into `folder`).
const JSON_RUNS: [&[&str]; 10] = [
    &["info", "dist/SeatHarvester.fmu"],
    &["simulate", "--stop", "1"],
    &["cosim", "examples/semi-active.ssp", "--stop", "1"],
    &[
        "assess",
        "examples/records/day/field_semicolon.csv",
        "--columns",
        "X,Y,Z",
    ],
    &[
        "optimize",
        "--generations",
        "2",
        "--population",
        "4",
        "--out",
        "OUT/ga",
    ],
    &["study", "--out", "OUT/study"],
    &["guidance", "--out", "OUT/guidance"],
    &[
        "calibrate",
        "examples/campaign/CAMPAIGN.toml",
        "--fit",
        "k2=5000:40000",
        "--out",
        "OUT/calibrated",
    ],
    &["spectrum", "--out", "OUT/spectrum"],
    &[
        "monitor",
        "examples/records/day/road_in_g.csv",
        "--rate",
        "1000",
        "--columns",
        "X,Y,Z",
    ],
];

/// Every field path of a JSON value (`a.b`, `a[].c`) with the kinds of its values.
fn fields(value: &serde_json::Value, path: &str, found: &mut Vec<(String, Vec<&'static str>)>) {
    use serde_json::Value;
    let kind = match value {
        Value::Null => "null",
        Value::Bool(_) => "boolean",
        Value::Number(_) => "number",
        Value::String(_) => "string",
        Value::Array(_) => "array",
        Value::Object(_) => "object",
    };
    if !path.is_empty() {
        match found.iter_mut().find(|(known, _)| known == path) {
            Some((_, kinds)) if !kinds.contains(&kind) => {
                kinds.push(kind);
                kinds.sort_unstable();
            }
            Some(_) => {}
            None => found.push((path.to_string(), vec![kind])),
        }
    }
    match value {
        Value::Object(map) => {
            for (key, item) in map {
                let child = if path.is_empty() {
                    key.clone()
                } else {
                    format!("{path}.{key}")
                };
                fields(item, &child, found);
            }
        }
        Value::Array(items) => {
            for item in items {
                fields(item, &format!("{path}[]"), found);
            }
        }
        _ => {}
    }
}

fn json_page() -> String {
    let folder = tempfile::tempdir().unwrap();
    let out = folder.path().to_str().unwrap().to_string();
    let mut page = String::from(
        "# JSON answers\n\nWhat each command prints with `--json`, field by field (`a.b` is field `b` \
         of object `a`, `a[]` an element of array `a`), generated from one run of each on the \
         example inputs (`harness/tests/documentation.rs` checks that it is what the program \
         prints; `SEAT_UPDATE_DOCS=1 cargo test -p harness --test documentation` writes it \
         anew). A field that is absent in that run (an optional one) is not listed. `monitor \
         --json` prints JSON lines, one object per event; `reproduce --json` prints the report's \
         data, as `report/report.json` holds it.\n",
    );
    for run in JSON_RUNS {
        let arguments: Vec<String> = run
            .iter()
            .map(|argument| argument.replace("OUT", &out))
            .chain(["--json".to_string()])
            .collect();
        let arguments: Vec<&str> = arguments.iter().map(String::as_str).collect();
        let text = printed(&arguments);
        let mut found = Vec::new();
        match serde_json::from_str::<serde_json::Value>(&text) {
            Ok(value) => fields(&value, "", &mut found),
            // JSON lines, one object each.
            Err(_) => {
                for line in text.lines() {
                    let value: serde_json::Value = serde_json::from_str(line)
                        .unwrap_or_else(|error| panic!("{arguments:?}: not JSON: {error}: {line}"));
                    fields(&value, "", &mut found);
                }
            }
        }
        let shown: Vec<&str> = run
            .iter()
            .map(|argument| argument.strip_prefix("OUT/").unwrap_or(argument))
            .collect();
        page.push_str(&format!(
            "\n## `harness {}`\n\n`harness {} --json`:\n\n| field | kind |\n|---|---|\n",
            run[0],
            shown.join(" ")
        ));
        for (path, kinds) in found {
            page.push_str(&format!("| `{path}` | {} |\n", kinds.join(" or ")));
        }
    }
    page
}

#[test]
fn the_generated_reference_pages_are_what_the_program_prints() {
    packed_fmu();
    let reference = workspace_root().join("docs/src/reference");
    let update = std::env::var("SEAT_UPDATE_DOCS").as_deref() == Ok("1");
    for (name, generated) in [
        ("commands.md", commands_page()),
        ("variables.md", variables_page()),
        ("json.md", json_page()),
    ] {
        let path = reference.join(name);
        if update {
            std::fs::write(&path, &generated).unwrap();
            continue;
        }
        let committed = std::fs::read_to_string(&path).unwrap_or_default();
        assert!(
            committed == generated,
            "{} is not what the program prints now: write it anew with SEAT_UPDATE_DOCS=1 \
             cargo test -p harness --test documentation",
            path.display()
        );
    }
}

/// The anchor mdBook (and GitHub) give a heading: lower case, spaces to `-`, other
/// punctuation dropped.
fn anchor(heading: &str) -> String {
    heading
        .trim()
        .to_lowercase()
        .chars()
        .filter_map(|c| match c {
            ' ' => Some('-'),
            c if c.is_alphanumeric() || c == '-' || c == '_' => Some(c),
            _ => None,
        })
        .collect()
}

/// The links of a Markdown text and the anchors of its headings.
fn links_and_anchors(text: &str) -> (Vec<String>, BTreeSet<String>) {
    use pulldown_cmark::{Event, HeadingLevel, Parser, Tag, TagEnd};
    let (mut links, mut anchors) = (Vec::new(), BTreeSet::new());
    let mut heading: Option<String> = None;
    for event in Parser::new(text) {
        match event {
            Event::Start(Tag::Link { dest_url, .. })
            | Event::Start(Tag::Image { dest_url, .. }) => links.push(dest_url.to_string()),
            Event::Start(Tag::Heading { level, .. }) if level <= HeadingLevel::H6 => {
                heading = Some(String::new())
            }
            Event::Text(text) | Event::Code(text) => {
                if let Some(heading) = heading.as_mut() {
                    heading.push_str(&text);
                }
            }
            Event::End(TagEnd::Heading(_)) => {
                if let Some(heading) = heading.take() {
                    anchors.insert(anchor(&heading));
                }
            }
            _ => {}
        }
    }
    (links, anchors)
}

#[test]
fn every_link_leads_to_a_file_and_heading_that_exist() {
    let root = workspace_root();
    let mut pages = vec![root.join("README.md")];
    pages.extend(markdown_files(&root.join("docs/src")));
    let mut broken = Vec::new();
    for page in &pages {
        let text = std::fs::read_to_string(page).unwrap();
        let (links, own_anchors) = links_and_anchors(&text);
        for link in links {
            if link.starts_with("http://")
                || link.starts_with("https://")
                || link.starts_with("mailto:")
            {
                continue;
            }
            let (file, fragment) = link.split_once('#').unwrap_or((&link, ""));
            let target = if file.is_empty() {
                page.clone()
            } else {
                page.parent().unwrap().join(file)
            };
            if !target.exists() {
                broken.push(format!("{}: {link}: no such file", page.display()));
                continue;
            }
            if !fragment.is_empty() {
                let anchors = if file.is_empty() {
                    own_anchors.clone()
                } else {
                    links_and_anchors(&std::fs::read_to_string(&target).unwrap()).1
                };
                if !anchors.contains(fragment) {
                    broken.push(format!("{}: {link}: no such heading", page.display()));
                }
            }
        }
    }
    assert!(broken.is_empty(), "broken links:\n{}", broken.join("\n"));
}

#[test]
fn every_page_of_the_book_is_in_its_summary() {
    let source = workspace_root().join("docs/src");
    let summary = std::fs::read_to_string(source.join("SUMMARY.md")).unwrap();
    let (listed, _) = links_and_anchors(&summary);
    let listed: BTreeSet<PathBuf> = listed.iter().map(|link| source.join(link)).collect();
    for page in markdown_files(&source) {
        if page.ends_with("SUMMARY.md") {
            continue;
        }
        assert!(
            listed.contains(&page),
            "{} is not in SUMMARY.md",
            page.display()
        );
    }
}
