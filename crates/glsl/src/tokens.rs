//! A GLSL lexer just precise enough to find global declarations and rename tokens without touching
//! comments or preprocessor lines. Every token keeps its byte span in the stage's source.

/// What a token is.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Kind {
    Identifier,
    Number,
    /// One punctuation character (`{`, `;`, `[`, …) or an operator character.
    Punct,
    /// A whole preprocessor line (`#version 100`, `#ifdef GL_ES`), continuation lines included.
    Directive,
}

/// One token: its kind and its byte range in the source.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Token {
    pub kind: Kind,
    pub start: usize,
    pub end: usize,
}

impl Token {
    /// The token's text in `source`.
    pub fn text<'a>(&self, source: &'a str) -> &'a str {
        &source[self.start..self.end]
    }
}

/// The tokens of `source`, comments and whitespace dropped. Never fails: an unknown character is a
/// one-character `Punct` (glslang reports it; this lexer only has to keep its place).
pub fn tokenize(source: &str) -> Vec<Token> {
    let bytes = source.as_bytes();
    let mut tokens = Vec::new();
    let mut i = 0;
    // A directive starts where only whitespace precedes `#` on its line.
    let mut line_start = true;
    while i < bytes.len() {
        let c = bytes[i];
        if c == b'\n' {
            line_start = true;
            i += 1;
            continue;
        }
        if c.is_ascii_whitespace() {
            i += 1;
            continue;
        }
        if c == b'/' && bytes.get(i + 1) == Some(&b'/') {
            while i < bytes.len() && bytes[i] != b'\n' {
                i += 1;
            }
            continue;
        }
        if c == b'/' && bytes.get(i + 1) == Some(&b'*') {
            i += 2;
            while i < bytes.len() && !(bytes[i] == b'*' && bytes.get(i + 1) == Some(&b'/')) {
                i += 1;
            }
            i = (i + 2).min(bytes.len());
            continue;
        }
        let start = i;
        if c == b'#' && line_start {
            // To the end of the line, following backslash continuations.
            while i < bytes.len() && bytes[i] != b'\n' {
                if bytes[i] == b'\\' && bytes.get(i + 1) == Some(&b'\n') {
                    i += 1;
                }
                i += 1;
            }
            tokens.push(Token { kind: Kind::Directive, start, end: i });
            continue;
        }
        line_start = false;
        let kind = if c == b'_' || c.is_ascii_alphabetic() {
            while i < bytes.len() && (bytes[i] == b'_' || bytes[i].is_ascii_alphanumeric()) {
                i += 1;
            }
            Kind::Identifier
        } else if c.is_ascii_digit() || (c == b'.' && bytes.get(i + 1).is_some_and(u8::is_ascii_digit)) {
            while i < bytes.len() && (bytes[i].is_ascii_alphanumeric() || bytes[i] == b'.') {
                // An exponent's sign belongs to the number.
                let exponent = matches!(bytes[i], b'e' | b'E') && matches!(bytes.get(i + 1), Some(b'+' | b'-'));
                i += if exponent { 2 } else { 1 };
            }
            Kind::Number
        } else {
            // One whole UTF-8 character, so spans stay on character boundaries.
            i += source[i..].chars().next().map_or(1, char::len_utf8);
            Kind::Punct
        };
        tokens.push(Token { kind, start, end: i });
    }
    tokens
}

#[cfg(test)]
mod tests {
    use super::*;

    fn texts(source: &str) -> Vec<&str> {
        tokenize(source).iter().map(|t| t.text(source)).collect()
    }

    #[test]
    fn comments_and_directives_are_kept_apart() {
        let source =
            "#version 100\n// uniform vec3 no;\nuniform /* x */ vec3 uA[4];\n  #ifdef GL_ES\nfloat x = 1.5e-3;";
        assert_eq!(
            texts(source),
            [
                "#version 100",
                "uniform",
                "vec3",
                "uA",
                "[",
                "4",
                "]",
                ";",
                "#ifdef GL_ES",
                "float",
                "x",
                "=",
                "1.5e-3",
                ";"
            ]
        );
    }

    #[test]
    fn a_hash_inside_a_line_is_not_a_directive_and_non_ascii_keeps_boundaries() {
        let source = "a # b\nç;";
        assert_eq!(texts(source), ["a", "#", "b", "ç", ";"]);
    }
}
