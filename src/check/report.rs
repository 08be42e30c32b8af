//! `sinew check FILE --report PATH`: the findings as a page to share — HTML (`.html`) or
//! Markdown (anything else) — with pictures of the worst poses where the caller rendered them.

use super::Report;

/// A picture of finding `finding` (index into `Report::findings`), `path` relative to the
/// report, with a caption.
#[derive(Clone, Debug)]
pub struct Picture {
    pub finding: usize,
    pub path: String,
    pub caption: String,
}

fn escape(s: &str) -> String {
    s.replace('&', "&amp;").replace('<', "&lt;").replace('>', "&gt;").replace('"', "&quot;")
}

/// The report as one self-contained HTML page (pictures linked, not embedded). `note` says why
/// pictures are missing, when they are.
pub fn html(report: &Report, pictures: &[Picture], note: Option<&str>) -> String {
    let mut s = String::from(
        "<!doctype html>\n<html><head><meta charset=\"utf-8\"><title>sinew rig check</title>\n<style>body{font-family:sans-serif;margin:2em}table{border-collapse:collapse}td,th{border:1px solid #ccc;padding:4px 8px;vertical-align:top;text-align:left}.error{color:#b00}.warning{color:#a60}.info{color:#666}img{max-width:640px;display:block}</style></head><body>\n",
    );
    s += &format!("<h1>Rig check: {}</h1>\n", escape(&report.file));
    let count = |sev: super::Severity| report.findings.iter().filter(|f| f.severity == sev).count();
    s += &format!(
        "<p>{} finding(s): {} error(s), {} warning(s), {} info.</p>\n",
        report.findings.len(),
        count(super::Severity::Error),
        count(super::Severity::Warning),
        count(super::Severity::Info)
    );
    if !report.findings.is_empty() {
        s += "<table><tr><th>#</th><th>severity</th><th>code</th><th>object</th><th>count</th><th>message</th></tr>\n";
        for (i, f) in report.findings.iter().enumerate() {
            let sev = f.severity.as_str();
            s += &format!(
                "<tr><td>{i}</td><td class=\"{sev}\">{sev}</td><td><code>{}</code></td><td><code>{}</code></td><td>{}</td><td>{}</td></tr>\n",
                f.code,
                escape(&f.object),
                f.count.map(|c| c.to_string()).unwrap_or_default(),
                escape(&f.message)
            );
        }
        s += "</table>\n";
    }
    if !pictures.is_empty() {
        s += "<h2>Worst poses</h2>\n";
        for p in pictures {
            s += &format!(
                "<figure><img src=\"{}\" alt=\"finding {}\"><figcaption>#{}: {}</figcaption></figure>\n",
                escape(&p.path),
                p.finding,
                p.finding,
                escape(&p.caption)
            );
        }
    }
    if let Some(n) = note {
        s += &format!("<p><em>{}</em></p>\n", escape(n));
    }
    s += "</body></html>\n";
    s
}

/// The report as Markdown (a table, then the pictures).
pub fn markdown(report: &Report, pictures: &[Picture], note: Option<&str>) -> String {
    let cell = |s: &str| s.replace('|', "\\|").replace('\n', " ");
    let mut s = format!("# Rig check: {}\n\n{} finding(s)\n\n", report.file, report.findings.len());
    if !report.findings.is_empty() {
        s += "| # | severity | code | object | count | message |\n|---|---|---|---|---|---|\n";
        for (i, f) in report.findings.iter().enumerate() {
            s += &format!(
                "| {i} | {} | `{}` | `{}` | {} | {} |\n",
                f.severity.as_str(),
                f.code,
                cell(&f.object),
                f.count.map(|c| c.to_string()).unwrap_or_default(),
                cell(&f.message)
            );
        }
    }
    if !pictures.is_empty() {
        s += "\n## Worst poses\n\n";
        for p in pictures {
            s += &format!("![finding {}]({})\n\n#{}: {}\n\n", p.finding, p.path, p.finding, cell(&p.caption));
        }
    }
    if let Some(n) = note {
        s += &format!("\n_{n}_\n");
    }
    s
}
