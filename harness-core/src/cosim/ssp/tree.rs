//! A small element tree of an XML document, with the line of each element, so that every
//! error about an SSP file can name the element and where it is. Elements are matched by
//! their local names: SSP's three namespaces (ssd, ssc, ssv) use distinct names for the
//! elements read here, whatever prefixes a tool chose.

use quick_xml::events::{BytesStart, Event};
use quick_xml::Reader;

/// One element.
#[derive(Debug, Clone, PartialEq)]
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

/// The root element of `text`, or the XML error with its line.
pub fn parse(text: &str) -> Result<Element, String> {
    let mut reader = Reader::from_str(text);
    let line_of = |position: u64| {
        1 + text.as_bytes()[..(position as usize).min(text.len())]
            .iter()
            .filter(|&&byte| byte == b'\n')
            .count()
    };
    let mut stack: Vec<Element> = Vec::new();
    loop {
        let position = reader.buffer_position();
        let event = reader.read_event().map_err(|error| {
            format!(
                "XML error on line {}: {error}",
                line_of(reader.error_position())
            )
        })?;
        match event {
            Event::Start(start) => stack.push(element(&start, line_of(position))?),
            Event::Empty(start) => {
                let element = element(&start, line_of(position))?;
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

    #[test]
    fn elements_carry_their_line_local_name_and_attributes() {
        let root = parse(
            "<?xml version=\"1.0\"?>\n<ssd:A xmlns:ssd=\"u\" name=\"x &amp; y\">\n  <ssd:B k=\"1\"/>\n  <C>\n  </C>\n</ssd:A>\n",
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
        let error = parse("<a>\n<b>\n</a>").unwrap_err();
        assert!(error.contains("line"), "{error}");
        assert!(parse("").is_err());
    }
}
