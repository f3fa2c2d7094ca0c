//! `reproduce`'s sentences that state a result follow the result: run with settings that
//! change them (one seed or two, a GA too short to converge), each sentence says what its
//! numbers show, never "every seed" of one seed, never "below" for a figure above.

mod common;

fn reproduce(seeds: &[&str]) -> String {
    let folder = tempfile::tempdir().unwrap();
    let out = folder.path().join("report");
    let mut arguments = vec![
        "reproduce",
        common::packed_fmu().to_str().unwrap(),
        "--population",
        "6",
        "--generations",
        "2",
        "--no-semi-active",
        "--out",
        out.to_str().unwrap(),
        "--seeds",
    ];
    arguments.extend(seeds);
    let (ok, _, stderr) = common::harness(&arguments);
    assert!(ok, "{stderr}");
    std::fs::read_to_string(out.join("report.md")).unwrap()
}

#[test]
fn the_reports_sentences_follow_its_results() {
    let one = reproduce(&["1"]);
    // One seed: no sentence speaks of every seed, or of the seeds agreeing.
    assert!(!one.contains("Every seed"), "{one}");
    // The guidance comes with the weight of each assumption, its warnings and its figure.
    assert!(
        one.contains("#### The weight of each assumption")
            && one.contains("| Lc low | 0.15 m (as modelled 0.25) |")
            && one.contains("- warning: Lc over 0.15–0.35 m moves")
            && one.contains("](sensitivity.png)"),
        "{one}"
    );
    assert!(
        one.contains("One seed was run, so whether the seeds agree is not known"),
        "{one}"
    );
    assert!(
        one.contains("The one seed's checked design (seed 1)"),
        "{one}"
    );
    // Two generations of six: the compass search improves on the GA, and the report's
    // optimum is the compass search's design, said so wherever it is named.
    assert!(
        one.contains("ompass search from seed 1's GA answer finds a design")
            && one.contains("that GA run had not converged"),
        "{one}"
    );
    assert!(
        one.contains("At our optimum (the compass search's design from seed 1's GA answer"),
        "{one}"
    );
    // Whatever the numbers, a figure below the paper's says "below", one above "above".
    for line in one
        .lines()
        .filter(|line| line.starts_with("| RMS seat acceleration at the optimum"))
    {
        let cells: Vec<&str> = line.split('|').map(str::trim).collect();
        let number = |cell: &str| {
            cell.split_whitespace()
                .next()
                .unwrap()
                .parse::<f64>()
                .unwrap()
        };
        let (paper, ours) = (number(cells[2]), number(cells[3]));
        let expected = if ours < paper {
            "below the paper's"
        } else {
            "above the paper's"
        };
        assert!(cells[4].contains(expected), "{line}");
    }

    let two = reproduce(&["1,2"]);
    assert!(!two.contains("One seed was run"), "{two}");
    assert!(
        two.contains("All 2 seeds find the same design")
            || two.contains("The 2 seeds' designs differ by more than 0.1 %"),
        "{two}"
    );
    assert!(
        two.contains("Every seed's checked design (seeds 1 and 2)")
            || two.contains("The checked designs of seed")
            || two.contains("No checked design"),
        "{two}"
    );
}
