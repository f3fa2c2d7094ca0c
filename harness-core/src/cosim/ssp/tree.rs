//! A small element tree of an XML document, with the line of each element, so that every
//! error about an SSP file can name the element and where it is. Elements are matched by
//! their local names: SSP's three namespaces (ssd, ssc, ssv) use distinct names for the
//! elements read here, whatever prefixes a tool chose.

use quick_xml::events::{BytesStart, Event};
use quick_xml::Reader;

/// One element. It is neither cloned nor compared, and it is dropped without recursion (see
/// its `Drop`), so that a tree as deep as a raised `--max-ssp-depth` allows cannot overflow
/// the stack; every walk over it here is a loop.
pub struct Element {
    /// The name as written, with its prefix (`ssd:Component`).
    pub qualified_name: String,
    /// The local name (`Component`).
    pub name: String,
    pub attributes: Vec<(String, String)>,
    pub children: Vec<Element>,
    /// The 1-based line of its start tag.
    pub line: usize,
}

impl std::fmt::Debug for Element {
    /// The element itself and how many children it has, not the whole subtree.
    fn fmt(&self, formatter: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(
            formatter,
            "{} with {} children",
            self.describe(),
            self.children.len()
        )
    }
}

impl Drop for Element {
    /// Drops the descendants from a list of its own instead of one call deeper per level.
    fn drop(&mut self) {
        let mut pending = std::mem::take(&mut self.children);
        while let Some(mut element) = pending.pop() {
            pending.append(&mut element.children);
        }
    }
}

impl Element {
    pub fn attribute(&self, key: &str) -> Option<&str> {
        self.attributes
            .iter()
            .find(|(name, _)| name == key)
            .map(|(_, value)| value.as_str())
    }

    /// The children called `name`.
    pub fn children_named<'a>(&'a self, name: &'a str) -> impl Iterator<Item = &'a Element> + 'a {
        self.children.iter().filter(move |child| child.name == name)
    }

    /// The first child called `name`.
    pub fn child(&self, name: &str) -> Option<&Element> {
        self.children.iter().find(|child| child.name == name)
    }

    /// The first element called `name` among this one and its descendants, in document
    /// order, found by a loop over a list of its own (not by recursion).
    pub fn find(&self, name: &str) -> Option<&Element> {
        let mut pending = vec![self];
        while let Some(element) = pending.pop() {
            if element.name == name {
                return Some(element);
            }
            pending.extend(element.children.iter().rev());
        }
        None
    }

    /// How an error names it: `<ssd:Connection startElement="seat" …> (line 42)`.
    pub fn describe(&self) -> String {
        let mut text = format!("<{}", self.qualified_name);
        for (key, value) in self.attributes.iter().take(4) {
            if !key.starts_with("xmlns") {
                text.push_str(&format!(" {key}=\"{value}\""));
            }
        }
        format!("{text}> (line {})", self.line)
    }
}

/// How large a document may be: the deepest nesting and the most elements.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct TreeLimits {
    pub max_depth: usize,
    pub max_elements: usize,
}

/// The root element of `text`, or the XML error with its line. The lines are counted as the
/// reader goes (each byte once), and a document nested deeper than `limits.max_depth` or with
/// more than `limits.max_elements` elements is refused where it crosses the limit, so no
/// document can make the tree deep enough to overflow the stack of any walk over it.
pub fn parse(text: &str, limits: TreeLimits) -> Result<Element, String> {
    let mut reader = Reader::from_str(text);
    let bytes = text.as_bytes();
    // The line at `counted` bytes: advanced forwards only.
    let (mut counted, mut line) = (0usize, 1usize);
    let mut line_of = |position: u64| {
        let position = (position as usize).min(bytes.len());
        if position > counted {
            line += bytes[counted..position]
                .iter()
                .filter(|&&byte| byte == b'\n')
                .count();
            counted = position;
        }
        line
    };
    let mut stack: Vec<Element> = Vec::new();
    let mut elements = 0usize;
    let mut count = |line: usize, depth: usize| -> Result<(), String> {
        elements += 1;
        if elements > limits.max_elements {
            return Err(format!(
                "line {line}: more than {} elements (raise --max-ssp-elements)",
                limits.max_elements
            ));
        }
        if depth > limits.max_depth {
            return Err(format!(
                "line {line}: elements nested deeper than {} (raise --max-ssp-depth)",
                limits.max_depth
            ));
        }
        Ok(())
    };
    loop {
        let position = reader.buffer_position();
        let event = match reader.read_event() {
            Ok(event) => event,
            Err(error) => {
                let at = line_of(reader.error_position());
                return Err(format!("XML error on line {at}: {error}"));
            }
        };
        match event {
            Event::Start(start) => {
                let at = line_of(position);
                count(at, stack.len() + 1)?;
                stack.push(element(&start, at)?);
            }
            Event::Empty(start) => {
                let at = line_of(position);
                count(at, stack.len() + 1)?;
                let element = element(&start, at)?;
                match stack.last_mut() {
                    Some(parent) => parent.children.push(element),
                    None => return Ok(element),
                }
            }
            Event::End(_) => {
                let element = stack.pop().ok_or("an end tag without its start")?;
                match stack.last_mut() {
                    Some(parent) => parent.children.push(element),
                    None => return Ok(element),
                }
            }
            Event::Eof => {
                return Err("the document has no root element, or it is not closed".into())
            }
            _ => {}
        }
    }
}

fn element(start: &BytesStart, line: usize) -> Result<Element, String> {
    let qualified_name = start.name().as_ref().to_string();
    let name = qualified_name
        .rsplit(':')
        .next()
        .unwrap_or(&qualified_name)
        .to_string();
    let mut attributes = Vec::new();
    for attribute in start.attributes() {
        let attribute =
            attribute.map_err(|error| format!("line {line}: a malformed attribute: {error}"))?;
        let value = attribute
            .normalized_value(quick_xml::XmlVersion::Implicit1_0)
            .map_err(|error| format!("line {line}: {error}"))?
            .into_owned();
        attributes.push((attribute.key.as_ref().to_string(), value));
    }
    Ok(Element {
        qualified_name,
        name,
        attributes,
        children: Vec::new(),
        line,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    const LIMITS: TreeLimits = TreeLimits {
        max_depth: 64,
        max_elements: 1000,
    };

    #[test]
    fn elements_carry_their_line_local_name_and_attributes() {
        let root = parse(
            "<?xml version=\"1.0\"?>\n<ssd:A xmlns:ssd=\"u\" name=\"x &amp; y\">\n  <ssd:B k=\"1\"/>\n  <C>\n  </C>\n</ssd:A>\n",
            LIMITS,
        )
        .unwrap();
        assert_eq!(root.name, "A");
        assert_eq!(root.attribute("name"), Some("x & y"));
        assert_eq!(root.line, 2);
        assert_eq!(root.child("B").unwrap().line, 3);
        assert_eq!(root.child("C").unwrap().line, 4);
        assert!(root.child("B").unwrap().describe().contains("(line 3)"));
    }

    #[test]
    fn broken_documents_are_refused_with_a_line() {
        let error = parse("<a>\n<b>\n</a>", LIMITS).unwrap_err();
        assert!(error.contains("line"), "{error}");
        assert!(parse("", LIMITS).is_err());
    }

    #[test]
    fn lines_are_counted_once_and_right_to_the_end_of_a_long_document() {
        // 200 000 lines, then an element on each of the last three: counted as the reader
        // goes, the lines come out right without recounting from the start per element.
        let text = format!("<a>{}<b/>\n<c/>\n<d/>\n</a>", "\n".repeat(200_000));
        let root = parse(&text, LIMITS).unwrap();
        let lines: Vec<usize> = root.children.iter().map(|child| child.line).collect();
        assert_eq!(lines, [200_001, 200_002, 200_003]);
    }

    #[test]
    fn a_tree_far_deeper_than_the_stack_allows_a_recursion_is_parsed_searched_and_dropped() {
        // 200 000 levels: a recursive drop or search would overflow a test thread's stack.
        let depth = 200_000;
        let text = format!("{}<target/>{}", "<a>".repeat(depth), "</a>".repeat(depth));
        let limits = TreeLimits {
            max_depth: depth + 1,
            max_elements: depth + 1,
        };
        let root = parse(&text, limits).unwrap();
        assert_eq!(
            root.find("target").map(|found| found.children.len()),
            Some(0)
        );
        assert!(root.find("missing").is_none());
        assert!(format!("{root:?}").contains("with 1 children"));
        drop(root);
        // Refused half-way, the partly built tree is dropped as safely.
        let cut = format!("{}<b>", "<a>".repeat(depth));
        assert!(parse(&cut, limits).is_err());
    }

    #[test]
    fn depth_and_element_limits_are_exact() {
        let nested = |depth: usize| format!("{}{}", "<a>".repeat(depth), "</a>".repeat(depth));
        assert!(parse(&nested(64), LIMITS).is_ok());
        let error = parse(&nested(65), LIMITS).unwrap_err();
        assert!(error.contains("deeper than 64"), "{error}");
        let many = |count: usize| format!("<a>{}</a>", "<b/>".repeat(count - 1));
        assert!(parse(&many(1000), LIMITS).is_ok());
        let error = parse(&many(1001), LIMITS).unwrap_err();
        assert!(error.contains("more than 1000 elements"), "{error}");
    }
}
