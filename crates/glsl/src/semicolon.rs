//! A missing `;` said where the student left it out: glslang reports it where it meets the next
//! token (`syntax error, unexpected IDENTIFIER, expecting COMMA or SEMICOLON`), often lines later
//! after a blank line; compilers students know point right after the previous token instead.

use crate::tokens::{Kind, Token};

/// The GLSL ES keywords the lexer of [`crate::tokens`] gives as identifiers (GLSL ES 1.00 §3.7 and 3.00
/// §3.8, the reserved words left out): an `IDENTIFIER` in glslang's words is none of them.
const KEYWORDS: &[&str] = &[
    "attribute",
    "const",
    "uniform",
    "varying",
    "layout",
    "centroid",
    "flat",
    "smooth",
    "invariant",
    "break",
    "continue",
    "do",
    "for",
    "while",
    "switch",
    "case",
    "default",
    "if",
    "else",
    "in",
    "out",
    "inout",
    "float",
    "int",
    "void",
    "bool",
    "true",
    "false",
    "lowp",
    "mediump",
    "highp",
    "precision",
    "discard",
    "return",
    "mat2",
    "mat3",
    "mat4",
    "mat2x2",
    "mat2x3",
    "mat2x4",
    "mat3x2",
    "mat3x3",
    "mat3x4",
    "mat4x2",
    "mat4x3",
    "mat4x4",
    "vec2",
    "vec3",
    "vec4",
    "ivec2",
    "ivec3",
    "ivec4",
    "bvec2",
    "bvec3",
    "bvec4",
    "uint",
    "uvec2",
    "uvec3",
    "uvec4",
    "sampler2D",
    "sampler3D",
    "samplerCube",
    "sampler2DShadow",
    "samplerCubeShadow",
    "sampler2DArray",
    "sampler2DArrayShadow",
    "isampler2D",
    "isampler3D",
    "isamplerCube",
    "isampler2DArray",
    "usampler2D",
    "usampler3D",
    "usamplerCube",
    "usampler2DArray",
    "struct",
];

/// glslang's names of punctuation tokens (its grammar's), by the character they start with.
const PUNCTUATION: &[(&str, char)] = &[
    ("LEFT_PAREN", '('),
    ("RIGHT_PAREN", ')'),
    ("LEFT_BRACKET", '['),
    ("RIGHT_BRACKET", ']'),
    ("LEFT_BRACE", '{'),
    ("RIGHT_BRACE", '}'),
    ("DOT", '.'),
    ("COMMA", ','),
    ("COLON", ':'),
    ("EQUAL", '='),
    ("SEMICOLON", ';'),
    ("BANG", '!'),
    ("DASH", '-'),
    ("TILDE", '~'),
    ("PLUS", '+'),
    ("STAR", '*'),
    ("SLASH", '/'),
    ("PERCENT", '%'),
    ("LEFT_ANGLE", '<'),
    ("RIGHT_ANGLE", '>'),
    ("VERTICAL_BAR", '|'),
    ("CARET", '^'),
    ("AMPERSAND", '&'),
    ("QUESTION", '?'),
    ("INC_OP", '+'),
    ("DEC_OP", '-'),
    ("LE_OP", '<'),
    ("GE_OP", '>'),
    ("EQ_OP", '='),
    ("NE_OP", '!'),
    ("AND_OP", '&'),
    ("OR_OP", '|'),
    ("XOR_OP", '^'),
    ("MUL_ASSIGN", '*'),
    ("DIV_ASSIGN", '/'),
    ("ADD_ASSIGN", '+'),
    ("MOD_ASSIGN", '%'),
    ("LEFT_OP", '<'),
    ("RIGHT_OP", '>'),
    ("SUB_ASSIGN", '-'),
    ("LEFT_ASSIGN", '<'),
    ("RIGHT_ASSIGN", '>'),
    ("AND_ASSIGN", '&'),
    ("XOR_ASSIGN", '^'),
    ("OR_ASSIGN", '|'),
];

/// Whether `token` of `text` is the token glslang names `name` (`IDENTIFIER`, `FLOATCONSTANT`,
/// `RIGHT_BRACE`, `VEC3`, `HIGH_PRECISION`, …).
fn is_named(name: &str, token: &Token, text: &str) -> bool {
    let word = token.text(text);
    match name {
        "IDENTIFIER" | "TYPE_NAME" => token.kind == Kind::Identifier && !KEYWORDS.contains(&word),
        "BOOLCONSTANT" => matches!(word, "true" | "false"),
        n if n.ends_with("CONSTANT") => token.kind == Kind::Number,
        n => match PUNCTUATION.iter().find(|(p, _)| *p == n) {
            Some((_, c)) => token.kind == Kind::Punct && word.starts_with(*c),
            None => {
                let keyword = match word {
                    "highp" => "HIGH_PRECISION".to_string(),
                    "mediump" => "MEDIUM_PRECISION".to_string(),
                    "lowp" => "LOW_PRECISION".to_string(),
                    w => w.to_ascii_uppercase(),
                };
                token.kind == Kind::Identifier && keyword == n
            }
        },
    }
}

/// Whether `tokens[k]` can end an expression or a declaration: a name, a number, `)`, `]`, or the
/// second character of `++` / `--`.
fn ends_operand(tokens: &[Token], k: usize, text: &str) -> bool {
    let t = tokens[k];
    match (t.kind, t.text(text)) {
        (Kind::Number, _) | (Kind::Punct, ")" | "]") => true,
        (Kind::Identifier, word) => !KEYWORDS.contains(&word) || matches!(word, "true" | "false"),
        (Kind::Punct, sign @ ("+" | "-")) => {
            k >= 2
                && tokens[k - 1].end == t.start
                && tokens[k - 1].text(text) == sign
                && ends_operand(tokens, k - 2, text)
        }
        _ => false,
    }
}

/// The index of the token of `tokens` after which the `;` glslang's syntax error `message`, at byte
/// `line_start` of `text` (the start of the line it names), is missing; `None` when the message is not
/// about a missing `;` (glslang reports one where it meets the next token: `syntax error, unexpected
/// IDENTIFIER, expecting COMMA or SEMICOLON`, often lines after the statement that lacks it).
pub(crate) fn missing_semicolon(message: &str, text: &str, tokens: &[Token], line_start: usize) -> Option<usize> {
    let rest = message.strip_prefix("syntax error, unexpected ")?;
    let (unexpected, expecting) = rest.split_once(", expecting ")?;
    if !expecting.split_whitespace().any(|w| w == "SEMICOLON") || tokens.is_empty() {
        return None;
    }
    // `}` ends a statement that needs no `;`, but a struct's declaration needs one after it.
    let after_statement = |k: usize| !matches!(tokens[k].text(text), ";" | "{");
    if unexpected == "end of file" || line_start >= text.len() {
        return Some(tokens.len() - 1).filter(|k| after_statement(*k));
    }
    let line_end = text[line_start..].find('\n').map_or(text.len(), |e| line_start + e);
    // The tokens of glslang's line that may be the unexpected one, each with the token before it.
    let on_line = tokens.iter().enumerate().filter(|(_, t)| (line_start..line_end).contains(&t.start));
    let punctuation = PUNCTUATION.iter().any(|(p, _)| *p == unexpected);
    let mut first_on_line = None;
    for (i, t) in on_line {
        let Some(k) = i.checked_sub(1) else { continue };
        let prev_on_earlier_line = tokens[k].end <= line_start;
        if prev_on_earlier_line && after_statement(k) {
            first_on_line.get_or_insert(k);
        }
        if !is_named(unexpected, t, text) {
            continue;
        }
        // At the start of a line, whatever comes next, the statement before ended with that line; within
        // a line, a new statement must start after an expression (`float = 1.0;` lacks no `;`).
        let starts_statement = !punctuation || unexpected == "RIGHT_BRACE";
        if (prev_on_earlier_line && after_statement(k)) || (starts_statement && ends_operand(tokens, k, text)) {
            return Some(k);
        }
    }
    // The named token is not on the line (a name this does not know): the line's first token, when the
    // statement before it has not ended.
    first_on_line.filter(|_| !punctuation)
}

/// What the student wrote before the missing `;` after `tokens[k]`: its line from the start of the
/// statement (after the last `;`, `{` or `}` there), at most [`AFTER_CHARS`] characters (its end).
pub(crate) fn statement_before(text: &str, tokens: &[Token], k: usize) -> String {
    let line_start = text[..tokens[k].start].rfind('\n').map_or(0, |i| i + 1);
    let mut first = k;
    while first > 0 && tokens[first - 1].start >= line_start && !matches!(tokens[first - 1].text(text), ";" | "{" | "}")
    {
        first -= 1;
    }
    let written = text[tokens[first].start..tokens[k].end].trim();
    let count = written.chars().count();
    if count <= AFTER_CHARS {
        return written.to_string();
    }
    let tail: String = written.chars().skip(count - (AFTER_CHARS - 1)).collect();
    format!("…{tail}")
}

/// The most characters of the statement a missing-`;` problem quotes.
const AFTER_CHARS: usize = 40;
