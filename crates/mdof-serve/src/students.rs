//! Who is asking: the roster (`--roster roster.csv`, columns `id`, `name` and optionally
//! `email`), the personal links (`BASE/s/TOKEN`, a random 128-bit token in base64url, of
//! which only the SHA-256 hash is stored), and reading a request's token from its session
//! cookie or its `Authorization: Bearer` header.

use super::storage::Student;
use mdof_input::diagnostic::{printable, Diagnostic, FileKind, Source};

/// A roster, for messages.
pub const ROSTER_FILE: FileKind = FileKind {
    what: "a roster",
    hint: "a roster is a CSV file with the columns id, name and email",
};

/// The session cookie's name.
pub const COOKIE: &str = "mdof_session";

/// Read a roster: a header line naming `id` and `name` (and optionally `email`), then one
/// student a line; quoted fields as in RFC 4180. A bad line is a diagnostic at its line and
/// column, naming the column.
pub fn roster(path: &str) -> Result<Vec<Student>, Diagnostic> {
    let source = Source::read(path, ROSTER_FILE)?;
    parse_roster(&source)
}

/// The students of a roster's text.
pub fn parse_roster(source: &Source) -> Result<Vec<Student>, Diagnostic> {
    let text: &str = &source.text;
    let mut lines = Vec::new();
    let mut start = 0;
    for line in text.split_inclusive('\n') {
        let end = start + line.len();
        let body = line.trim_end_matches(['\n', '\r']);
        if !body.trim().is_empty() {
            lines.push((start, body));
        }
        start = end;
    }
    let Some(&(head_at, head)) = lines.first() else {
        return Err(Diagnostic::new("the roster is empty")
            .in_file(source)
            .help("write a header line id,name,email and then one student a line"));
    };
    let header =
        fields(head, head_at).map_err(|(m, at)| Diagnostic::new(m).at(source, at..at + 1))?;
    let column = |name: &str| {
        header
            .iter()
            .position(|(f, _)| f.trim().eq_ignore_ascii_case(name))
    };
    let (Some(id), Some(name)) = (column("id"), column("name")) else {
        return Err(Diagnostic::new(
            "the roster's header line must name the columns `id` and `name`",
        )
        .at(source, head_at..head_at + head.len())
        .help("write the header line id,name,email (email may be left out)"));
    };
    let email = column("email");
    let mut out: Vec<Student> = Vec::new();
    for &(at, line) in &lines[1..] {
        let row = fields(line, at).map_err(|(m, at)| Diagnostic::new(m).at(source, at..at + 1))?;
        let get = |i: usize, key: &str| -> Result<(String, usize), Diagnostic> {
            match row.get(i) {
                Some((v, p)) if !v.trim().is_empty() => Ok((v.trim().to_string(), *p)),
                Some((_, p)) => Err(Diagnostic::new(format!("this student's `{key}` is empty"))
                    .at(source, *p..*p + 1)
                    .key(key)
                    .help("every student needs an id and a name")),
                None => Err(Diagnostic::new(format!("this line has no `{key}` column"))
                    .at(source, at..at + line.len())
                    .key(key)
                    .help("give every student a field for each column of the header")),
            }
        };
        let (sid, sid_at) = get(id, "id")?;
        let (sname, _) = get(name, "name")?;
        if sid.chars().any(|c| c.is_control() || c == '/') || sid.len() > 200 {
            return Err(Diagnostic::new(format!(
                "`{}` is not an id a link can carry",
                printable(&sid)
            ))
            .at(source, sid_at..sid_at + sid.len())
            .key("id")
            .help("an id is a matriculation number or a login: letters, digits, . _ - @"));
        }
        if out.iter().any(|s| s.id == sid) {
            return Err(Diagnostic::new(format!(
                "the id `{}` is in the roster twice",
                printable(&sid)
            ))
            .at(source, sid_at..sid_at + sid.len())
            .key("id")
            .help("give each student one line"));
        }
        let semail = email
            .and_then(|i| row.get(i))
            .map(|(v, _)| v.trim().to_string())
            .filter(|v| !v.is_empty());
        out.push(Student {
            id: sid,
            name: sname,
            email: semail,
        });
    }
    if out.is_empty() {
        return Err(Diagnostic::new("the roster lists no students")
            .in_file(source)
            .help(
                "write one student a line under the header: s1234,Ada Lovelace,ada@example.org",
            ));
    }
    Ok(out)
}

/// The fields of a CSV line with the byte offset of each in the file; a quote left open is
/// an error at its offset.
fn fields(line: &str, at: usize) -> Result<Vec<(String, usize)>, (String, usize)> {
    let mut out = Vec::new();
    let mut chars = line.char_indices().peekable();
    let mut field = String::new();
    let mut field_at = at;
    let mut quoted: Option<usize> = None;
    while let Some((i, c)) = chars.next() {
        match (quoted, c) {
            (Some(_), '"') if chars.peek().map(|p| p.1) == Some('"') => {
                chars.next();
                field.push('"');
            }
            (Some(_), '"') => quoted = None,
            (Some(_), c) => field.push(c),
            (None, '"') if field.trim().is_empty() => {
                field.clear();
                quoted = Some(at + i);
            }
            (None, ',') => {
                out.push((std::mem::take(&mut field), field_at));
                field_at = at + i + 1;
            }
            (None, c) => field.push(c),
        }
    }
    if let Some(q) = quoted {
        return Err(("this quoted field is not closed".into(), q));
    }
    out.push((field, field_at));
    Ok(out)
}

/// A new token: 128 random bits in base64url (22 characters).
pub fn new_token() -> Result<String, String> {
    let mut bytes = [0u8; 16];
    getrandom::fill(&mut bytes).map_err(|e| format!("no random numbers for the links: {e}"))?;
    Ok(base64url(&bytes))
}

/// Bytes in base64url without padding.
pub fn base64url(bytes: &[u8]) -> String {
    const ALPHABET: &[u8; 64] = b"ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789-_";
    let mut out = String::with_capacity(bytes.len() * 4 / 3 + 2);
    for chunk in bytes.chunks(3) {
        let n = chunk
            .iter()
            .enumerate()
            .fold(0u32, |n, (i, &b)| n | u32::from(b) << (16 - 8 * i));
        for k in 0..=chunk.len() {
            out.push(ALPHABET[(n >> (18 - 6 * k) & 63) as usize] as char);
        }
    }
    out
}

/// Whether a text could be a token: 22 characters of base64url.
pub fn plausible_token(t: &str) -> bool {
    t.len() == 22
        && t.bytes()
            .all(|b| b.is_ascii_alphanumeric() || b == b'-' || b == b'_')
}

/// The token of a request: its `Authorization: Bearer` header, else its session cookie.
pub fn token_of(headers: &hyper::HeaderMap) -> Option<String> {
    if let Some(auth) = headers
        .get(hyper::header::AUTHORIZATION)
        .and_then(|v| v.to_str().ok())
    {
        let (scheme, token) = auth.trim().split_once(' ')?;
        return scheme
            .eq_ignore_ascii_case("bearer")
            .then(|| token.trim().to_string());
    }
    headers
        .get_all(hyper::header::COOKIE)
        .iter()
        .filter_map(|v| v.to_str().ok())
        .flat_map(|v| v.split(';'))
        .find_map(|c| {
            let (k, v) = c.trim().split_once('=')?;
            (k == COOKIE).then(|| v.trim().to_string())
        })
}

/// The `Set-Cookie` value of a session: HttpOnly, SameSite=Strict, the whole site, for
/// 180 days.
pub fn session_cookie(token: &str) -> String {
    format!("{COOKIE}={token}; Path=/; HttpOnly; SameSite=Strict; Max-Age=15552000")
}

/// SHA-256 (FIPS 180-4) of `data`.
pub fn sha256(data: &[u8]) -> [u8; 32] {
    const K: [u32; 64] = [
        0x428a2f98, 0x71374491, 0xb5c0fbcf, 0xe9b5dba5, 0x3956c25b, 0x59f111f1, 0x923f82a4,
        0xab1c5ed5, 0xd807aa98, 0x12835b01, 0x243185be, 0x550c7dc3, 0x72be5d74, 0x80deb1fe,
        0x9bdc06a7, 0xc19bf174, 0xe49b69c1, 0xefbe4786, 0x0fc19dc6, 0x240ca1cc, 0x2de92c6f,
        0x4a7484aa, 0x5cb0a9dc, 0x76f988da, 0x983e5152, 0xa831c66d, 0xb00327c8, 0xbf597fc7,
        0xc6e00bf3, 0xd5a79147, 0x06ca6351, 0x14292967, 0x27b70a85, 0x2e1b2138, 0x4d2c6dfc,
        0x53380d13, 0x650a7354, 0x766a0abb, 0x81c2c92e, 0x92722c85, 0xa2bfe8a1, 0xa81a664b,
        0xc24b8b70, 0xc76c51a3, 0xd192e819, 0xd6990624, 0xf40e3585, 0x106aa070, 0x19a4c116,
        0x1e376c08, 0x2748774c, 0x34b0bcb5, 0x391c0cb3, 0x4ed8aa4a, 0x5b9cca4f, 0x682e6ff3,
        0x748f82ee, 0x78a5636f, 0x84c87814, 0x8cc70208, 0x90befffa, 0xa4506ceb, 0xbef9a3f7,
        0xc67178f2,
    ];
    let mut h: [u32; 8] = [
        0x6a09e667, 0xbb67ae85, 0x3c6ef372, 0xa54ff53a, 0x510e527f, 0x9b05688c, 0x1f83d9ab,
        0x5be0cd19,
    ];
    let mut msg = data.to_vec();
    msg.push(0x80);
    while msg.len() % 64 != 56 {
        msg.push(0);
    }
    msg.extend_from_slice(&((data.len() as u64) * 8).to_be_bytes());
    for block in msg.chunks(64) {
        let mut w = [0u32; 64];
        for (i, word) in block.chunks(4).enumerate() {
            w[i] = u32::from_be_bytes([word[0], word[1], word[2], word[3]]);
        }
        for i in 16..64 {
            let s0 = w[i - 15].rotate_right(7) ^ w[i - 15].rotate_right(18) ^ (w[i - 15] >> 3);
            let s1 = w[i - 2].rotate_right(17) ^ w[i - 2].rotate_right(19) ^ (w[i - 2] >> 10);
            w[i] = w[i - 16]
                .wrapping_add(s0)
                .wrapping_add(w[i - 7])
                .wrapping_add(s1);
        }
        let [mut a, mut b, mut c, mut d, mut e, mut f, mut g, mut hh] = h;
        for i in 0..64 {
            let s1 = e.rotate_right(6) ^ e.rotate_right(11) ^ e.rotate_right(25);
            let ch = (e & f) ^ (!e & g);
            let t1 = hh
                .wrapping_add(s1)
                .wrapping_add(ch)
                .wrapping_add(K[i])
                .wrapping_add(w[i]);
            let s0 = a.rotate_right(2) ^ a.rotate_right(13) ^ a.rotate_right(22);
            let maj = (a & b) ^ (a & c) ^ (b & c);
            let t2 = s0.wrapping_add(maj);
            (hh, g, f, e, d, c, b, a) = (g, f, e, d.wrapping_add(t1), c, b, a, t1.wrapping_add(t2));
        }
        for (x, y) in h.iter_mut().zip([a, b, c, d, e, f, g, hh]) {
            *x = x.wrapping_add(y);
        }
    }
    let mut out = [0u8; 32];
    for (i, x) in h.iter().enumerate() {
        out[4 * i..4 * i + 4].copy_from_slice(&x.to_be_bytes());
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    fn hex(b: &[u8]) -> String {
        b.iter().map(|x| format!("{x:02x}")).collect()
    }

    #[test]
    fn sha256_matches_the_standard_vectors() {
        assert_eq!(
            hex(&sha256(b"")),
            "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855"
        );
        assert_eq!(
            hex(&sha256(b"abc")),
            "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad"
        );
        assert_eq!(
            hex(&sha256(
                b"abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq"
            )),
            "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1"
        );
    }

    #[test]
    fn tokens_are_128_random_bits_in_base64url() {
        assert_eq!(base64url(b"\xfb\xff\xfe"), "-__-");
        assert_eq!(base64url(b"ab"), "YWI");
        let (a, b) = (new_token().unwrap(), new_token().unwrap());
        assert!(
            plausible_token(&a) && plausible_token(&b) && a != b,
            "{a} {b}"
        );
        let mut h = hyper::HeaderMap::new();
        h.insert(
            hyper::header::COOKIE,
            format!("x=1; {COOKIE}={a}").parse().unwrap(),
        );
        assert_eq!(token_of(&h), Some(a.clone()));
        h.insert(
            hyper::header::AUTHORIZATION,
            format!("Bearer {b}").parse().unwrap(),
        );
        assert_eq!(token_of(&h), Some(b));
    }

    #[test]
    fn a_roster_reads_and_bad_lines_are_placed() {
        let s = Source::new(
            "roster.csv",
            "id,name,email\ns1,\"Lovelace, Ada\",ada@x\ns2,Bob\n",
        );
        let r = parse_roster(&s).unwrap();
        assert_eq!(r[0].name, "Lovelace, Ada");
        assert_eq!(r[0].email.as_deref(), Some("ada@x"));
        assert_eq!((r[1].id.as_str(), r[1].email.as_deref()), ("s2", None));
        let bad = Source::new("roster.csv", "id,name\ns1,Ada\ns1,Bob\n");
        let d = parse_roster(&bad).unwrap_err();
        assert!(d.message.contains("twice"), "{}", d.message);
        assert_eq!(d.location(), Some((3, 1)));
        let empty_name = Source::new("roster.csv", "id,name\ns1,\n");
        let d = parse_roster(&empty_name).unwrap_err();
        assert_eq!(
            (d.key.as_deref(), d.location()),
            (Some("name"), Some((2, 4)))
        );
        let header = Source::new("roster.csv", "student,who\n");
        assert!(parse_roster(&header)
            .unwrap_err()
            .message
            .contains("`id` and `name`"));
    }
}
