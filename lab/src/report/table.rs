//! A plain table of text cells, rendered as Markdown, LaTeX or HTML.

/// A titled table: a header row and body rows of already formatted cells.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Table {
    /// What the table shows, in a few words.
    pub title: String,
    /// Column names.
    pub header: Vec<String>,
    /// Body rows, each as long as the header.
    pub rows: Vec<Vec<String>>,
}

impl Table {
    /// GitHub-flavoured Markdown, title as a bold line above the table.
    pub fn markdown(&self) -> String {
        let esc = |s: &str| s.replace('|', "\\|");
        let mut out = format!("**{}**\n\n", self.title);
        out.push_str(&format!("| {} |\n", self.header.iter().map(|h| esc(h)).collect::<Vec<_>>().join(" | ")));
        let align: Vec<&str> = (0..self.header.len()).map(|i| if i == 0 { ":---" } else { "---:" }).collect();
        out.push_str(&format!("| {} |\n", align.join(" | ")));
        for r in &self.rows {
            out.push_str(&format!("| {} |\n", r.iter().map(|c| esc(c)).collect::<Vec<_>>().join(" | ")));
        }
        out
    }

    /// A LaTeX `table` environment with a `tabular` (booktabs rules) and the title as caption.
    pub fn latex(&self) -> String {
        let cols = format!("l{}", "r".repeat(self.header.len().saturating_sub(1)));
        let mut out = String::from("\\begin{table}[ht]\n\\centering\n\\small\n");
        out.push_str(&format!("\\caption{{{}}}\n", latex_escape(&self.title)));
        out.push_str(&format!("\\begin{{tabular}}{{{cols}}}\n\\toprule\n"));
        out.push_str(&format!(
            "{} \\\\\n\\midrule\n",
            self.header.iter().map(|h| latex_escape(h)).collect::<Vec<_>>().join(" & ")
        ));
        for r in &self.rows {
            out.push_str(&format!("{} \\\\\n", r.iter().map(|c| latex_escape(c)).collect::<Vec<_>>().join(" & ")));
        }
        out.push_str("\\bottomrule\n\\end{tabular}\n\\end{table}\n");
        out
    }

    /// An HTML `<table>` with the title as caption.
    pub fn html(&self) -> String {
        let mut out = format!("<table>\n<caption>{}</caption>\n<thead><tr>", html_escape(&self.title));
        for h in &self.header {
            out.push_str(&format!("<th>{}</th>", html_escape(h)));
        }
        out.push_str("</tr></thead>\n<tbody>\n");
        for r in &self.rows {
            out.push_str("<tr>");
            for (i, c) in r.iter().enumerate() {
                let tag = if i == 0 { "th" } else { "td" };
                out.push_str(&format!("<{tag}>{}</{tag}>", html_escape(c)));
            }
            out.push_str("</tr>\n");
        }
        out.push_str("</tbody>\n</table>\n");
        out
    }
}

/// Escapes text for LaTeX.
pub fn latex_escape(s: &str) -> String {
    let mut out = String::with_capacity(s.len());
    for c in s.chars() {
        match c {
            '\\' => out.push_str("\\textbackslash{}"),
            '&' | '%' | '$' | '#' | '_' | '{' | '}' => {
                out.push('\\');
                out.push(c);
            }
            '~' => out.push_str("\\textasciitilde{}"),
            '^' => out.push_str("\\textasciicircum{}"),
            '>' => out.push_str("$>$"),
            '<' => out.push_str("$<$"),
            _ => out.push(c),
        }
    }
    out
}

/// Escapes text for HTML.
pub fn html_escape(s: &str) -> String {
    s.replace('&', "&amp;").replace('<', "&lt;").replace('>', "&gt;").replace('"', "&quot;")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn renders_every_format() {
        let t = Table {
            title: "T_1 & co".into(),
            header: vec!["a".into(), "b|c".into()],
            rows: vec![vec!["x>y".into(), "50%".into()]],
        };
        assert_eq!(t.markdown(), "**T_1 & co**\n\n| a | b\\|c |\n| :--- | ---: |\n| x>y | 50% |\n");
        assert!(t.latex().contains("T\\_1 \\& co"));
        assert!(t.latex().contains("x$>$y & 50\\% \\\\"));
        assert!(t.html().contains("<th>x&gt;y</th><td>50%</td>"));
    }
}
