//! Text from outside the harness (an FMU's messages, the names and values of an SSP file)
//! made safe to print on a terminal.
//!
//! A control character among them could be a terminal escape: one that recolours the
//! screen, retitles the window, moves the cursor over earlier lines or, on some terminals,
//! answers with keystrokes. [`printable`] shows every control character but the tab and the
//! line feed as U+FFFD, so what reaches the screen is what the text says.

/// `text` with every control character but the tab and the line feed shown as U+FFFD.
pub fn printable(text: &str) -> String {
    text.chars()
        .map(|c| {
            if c.is_control() && c != '\t' && c != '\n' {
                '\u{FFFD}'
            } else {
                c
            }
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn terminal_escapes_are_not_passed_on() {
        let hostile = "red \u{1b}[31mtext\u{1b}]0;title\u{7}\r\u{8}\u{9b}2J\tand\nmore";
        let shown = printable(hostile);
        assert!(
            !shown
                .chars()
                .any(|c| c.is_control() && c != '\t' && c != '\n'),
            "{shown:?}"
        );
        assert_eq!(
            shown,
            "red \u{FFFD}[31mtext\u{FFFD}]0;title\u{FFFD}\u{FFFD}\u{FFFD}\u{FFFD}2J\tand\nmore"
        );
    }

    #[test]
    fn ordinary_text_is_unchanged() {
        let text = "a_w = 0.27 m/s² über Straße\tseat\n";
        assert_eq!(printable(text), text);
    }
}
