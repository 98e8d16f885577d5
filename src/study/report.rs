//! Report pages: the markdown a command writes (report.md) as an HTML page a browser opens,
//! by pulldown-cmark (CommonMark with pipe tables).

use pulldown_cmark::{html, Options, Parser};

/// `md` as a standalone HTML page titled `title`.
pub fn html_page(title: &str, md: &str) -> String {
    let mut body = String::new();
    html::push_html(&mut body, Parser::new_ext(md, Options::ENABLE_TABLES));
    let title = title
        .replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;");
    format!(
        "<!DOCTYPE html>\n<html><head><meta charset=\"utf-8\"><title>{title}</title>\n<style>body{{font-family:sans-serif;margin:2em;max-width:1200px}} table{{border-collapse:collapse;font-size:85%}} td,th{{border:1px solid #ccc;padding:2px 6px;text-align:right}} img{{max-width:100%}}</style>\n</head><body>\n{body}</body></html>\n"
    )
}

#[cfg(test)]
mod tests {
    #[test]
    fn headings_tables_and_images_become_html() {
        let p = super::html_page(
            "a <b>",
            "# T\n\ntext `x`\n\n| a | b |\n|---|---|\n| 1 | 2 |\n\n![p](plots/p.png)\n",
        );
        for part in [
            "<title>a &lt;b&gt;</title>",
            "<h1>T</h1>",
            "<code>x</code>",
            "<th>a</th>",
            "<td>2</td>",
            "<img src=\"plots/p.png\" alt=\"p\"",
        ] {
            assert!(p.contains(part), "{part} in {p}");
        }
    }
}
