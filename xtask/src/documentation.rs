//! Each FMU's `documentation/index.html`: one page (`documentation.html`: head, style, title)
//! around the model's own body (`src/models/**/*.html`), whose `<!-- VARIABLES -->` line
//! becomes the variable table written from the model's variable list.

const PAGE: &str = include_str!("documentation.html");

/// The page of the FMU `identifier` with `body` and its `variables` table in place.
pub fn page(identifier: &str, body: &str, variables: &str) -> String {
    PAGE.replace("{{identifier}}", identifier).replace(
        "{{body}}",
        body.trim_end()
            .replace("<!-- VARIABLES -->", variables)
            .as_str(),
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_body_and_its_table_go_inside_one_page() {
        let page = page(
            "Wind",
            "<p>calm</p>\n<!-- VARIABLES -->\n",
            "<table></table>",
        );
        assert!(page.starts_with("<!DOCTYPE html>"));
        assert!(page.contains("<title>Wind.fmu</title>"));
        assert!(page.contains("<h1>Wind.fmu</h1>\n<p>calm</p>\n<table></table>\n</body>"));
        assert!(!page.contains("{{"));
    }
}
