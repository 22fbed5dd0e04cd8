//! The one XML writer of the project: the FMUs' `modelDescription.xml` (whose hash is the GUID,
//! so its bytes matter) and the systems' `SystemStructure.ssd`.
//!
//! Elements and attributes only, no text content: one element per line, indented two spaces
//! per level, attributes in the order given, every value escaped.

use std::fmt::Display;

/// An XML document being written.
pub struct XmlWriter {
    text: String,
    open: Vec<&'static str>,
}

impl Default for XmlWriter {
    fn default() -> Self {
        Self::new()
    }
}

impl XmlWriter {
    /// A document with its `<?xml ...?>` declaration (UTF-8).
    pub fn new() -> Self {
        XmlWriter {
            text: String::from("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"),
            open: Vec::new(),
        }
    }

    /// `<name ...>`: the elements written next are its children, until [`XmlWriter::end`].
    pub fn start(&mut self, name: &'static str, attributes: Attributes) {
        self.line(name, &attributes, ">");
        self.open.push(name);
    }

    /// `<name .../>`.
    pub fn empty(&mut self, name: &'static str, attributes: Attributes) {
        self.line(name, &attributes, "/>");
    }

    /// Closes the element opened last.
    pub fn end(&mut self) {
        let name = self.open.pop().expect("end() without an open element");
        self.indent();
        self.text += "</";
        self.text += name;
        self.text += ">\n";
    }

    /// The document; every element must be closed.
    pub fn finish(self) -> String {
        assert!(self.open.is_empty(), "unclosed elements: {:?}", self.open);
        self.text
    }

    fn line(&mut self, name: &str, attributes: &Attributes, close: &str) {
        self.indent();
        self.text += "<";
        self.text += name;
        self.text += &attributes.0;
        self.text += close;
        self.text += "\n";
    }

    fn indent(&mut self) {
        for _ in &self.open {
            self.text += "  ";
        }
    }
}

/// The attributes of an element, in the order they are added.
#[derive(Clone, Debug, Default)]
pub struct Attributes(String);

impl Attributes {
    pub fn new() -> Self {
        Attributes(String::new())
    }

    /// ` name="value"`, the value written with `Display` and escaped.
    pub fn with(mut self, name: &str, value: impl Display) -> Self {
        self.0 += " ";
        self.0 += name;
        self.0 += "=\"";
        self.0 += &escape(&value.to_string());
        self.0 += "\"";
        self
    }

    /// The attribute only when there is a value.
    pub fn with_some(self, name: &str, value: Option<impl Display>) -> Self {
        match value {
            Some(v) => self.with(name, v),
            None => self,
        }
    }
}

/// `s` as an attribute value between double quotes.
pub fn escape(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
        // A parser turns a raw line break or tab in an attribute into a space.
        .replace('\n', "&#10;")
        .replace('\r', "&#13;")
        .replace('\t', "&#9;")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn elements_nest_with_two_spaces_and_values_are_escaped() {
        let mut x = XmlWriter::new();
        x.start(
            "a",
            Attributes::new()
                .with("n", 1.5)
                .with_some("u", None::<&str>),
        );
        x.empty("b", Attributes::new().with("t", "x<\"&\n>y"));
        x.empty("c", Attributes::new());
        x.end();
        assert_eq!(
            x.finish(),
            "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<a n=\"1.5\">\n  <b t=\"x&lt;&quot;&amp;&#10;&gt;y\"/>\n  <c/>\n</a>\n"
        );
    }

    #[test]
    #[should_panic(expected = "unclosed")]
    fn an_unclosed_element_is_a_bug() {
        let mut x = XmlWriter::new();
        x.start("a", Attributes::new());
        x.finish();
    }
}
