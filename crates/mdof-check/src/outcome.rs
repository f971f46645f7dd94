//! What a part's check found before the marks — items right, carried forward and wrong,
//! each entry not simply right, the messages — and the marks it earns, in halves: a
//! matrix loses its marks per wrong entry, any other part earns its share of the items
//! right (work carried forward at the scheme's share), never full marks unless right.

use super::diagnoses::Diagnosis;
use super::message;
use super::report::{Entry, Place, Verdict};

/// What a part's check found.
#[derive(Default)]
pub(crate) struct Outcome {
    /// Items the system has (entries, equations, modes, values, steps).
    pub(crate) items: usize,
    /// Items right.
    pub(crate) right: usize,
    /// Items carried forward.
    pub(crate) carried: usize,
    /// For a matrix: wrong entries, a symmetric pair wrong alike once.
    pub(crate) wrong: usize,
    /// Marked per wrong entry (a matrix), not by the share of the items right.
    pub(crate) per_entry: bool,
    /// An entry does not parse.
    pub(crate) invalid: bool,
    /// The answer cannot be marked at all (of the wrong shape).
    pub(crate) unmarkable: bool,
    /// What the carried-forward items follow from (`[M]`).
    pub(crate) from: Vec<String>,
    /// The messages, with their markup.
    pub(crate) feedback: Vec<String>,
    /// The entries that are not simply right.
    pub(crate) entries: Vec<Entry>,
}

impl Outcome {
    /// An outcome of `items` items.
    pub(crate) fn of(items: usize) -> Outcome {
        Outcome {
            items,
            ..Outcome::default()
        }
    }

    /// A message.
    pub(crate) fn say(&mut self, m: impl Into<String>) {
        self.feedback.push(m.into());
    }

    /// An item carried forward from `from`.
    pub(crate) fn carry(&mut self, from: &str) {
        self.carried += 1;
        let from = from.strip_prefix("your ").unwrap_or(from);
        if !self.from.iter().any(|f| f == from) {
            self.from.push(from.to_string());
        }
    }

    /// An entry.
    pub(crate) fn entry(
        &mut self,
        place: Place,
        verdict: Verdict,
        expected: String,
        given: &str,
        diagnosis: Vec<Diagnosis>,
    ) {
        self.entries.push(Entry {
            place,
            verdict,
            expected: Some(expected),
            given: given.to_string(),
            diagnosis,
            carried_from: None,
        });
    }

    /// An entry carried forward from `from` (counted as such).
    pub(crate) fn carried_entry(
        &mut self,
        place: Place,
        expected: String,
        given: &str,
        from: &str,
    ) {
        self.carry(from);
        self.entries.push(Entry {
            place,
            verdict: Verdict::CarriedForward,
            expected: Some(expected),
            given: given.to_string(),
            diagnosis: Vec::new(),
            carried_from: Some(from.strip_prefix("your ").unwrap_or(from).to_string()),
        });
    }

    /// An entry that does not parse: graded invalid, with the reading of it.
    pub(crate) fn unreadable(&mut self, place: Place, expected: String, given: &str, why: String) {
        self.invalid = true;
        self.feedback.push(message::syntax(why));
        self.entry(
            place,
            Verdict::Invalid,
            expected,
            given,
            vec![Diagnosis::Invalid],
        );
    }

    /// The targets no value was matched to taken by the values that did not read (value k
    /// by target k where it is free, else the first free): each reported once, invalid with
    /// the value it stands for (`shown`), never also missing; `used` marks the targets taken.
    pub(crate) fn unreadable_take(&mut self, used: &mut [bool], shown: impl Fn(usize) -> String) {
        for e in self
            .entries
            .iter_mut()
            .filter(|e| e.verdict == Verdict::Invalid)
        {
            let Place::Mode {
                given: Some(k),
                system: None,
            } = e.place
            else {
                continue;
            };
            let own = k.checked_sub(1).filter(|&t| t < used.len() && !used[t]);
            let Some(t) = own.or_else(|| (0..used.len()).find(|&t| !used[t])) else {
                break;
            };
            used[t] = true;
            e.place = Place::Mode {
                given: Some(k),
                system: Some(t + 1),
            };
            e.expected = Some(shown(t));
        }
    }

    /// Whether a diagnosis is named by some entry.
    pub(crate) fn names(&self, d: Diagnosis) -> bool {
        self.entries.iter().any(|e| e.diagnosis.contains(&d))
    }

    /// The diagnoses of the entries, each once, in the order first named.
    pub(crate) fn diagnosis(&self) -> Vec<Diagnosis> {
        let mut out = Vec::new();
        for d in self.entries.iter().flat_map(|e| &e.diagnosis) {
            if !out.contains(d) {
                out.push(*d);
            }
        }
        out
    }

    /// The part's grade.
    pub(crate) fn verdict(&self) -> Verdict {
        let flawed = |v: Verdict| matches!(v, Verdict::Incorrect | Verdict::Invalid);
        if self.invalid {
            Verdict::Invalid
        } else if self.unmarkable || self.items == 0 {
            Verdict::Incorrect
        } else if self.right == self.items
            && self.wrong == 0
            && self.entries.iter().all(|e| e.verdict == Verdict::Correct)
        {
            Verdict::Correct
        } else if self.carried > 0
            && self.wrong == 0
            && !self.entries.iter().any(|e| flawed(e.verdict))
        {
            Verdict::CarriedForward
        } else {
            Verdict::Incorrect
        }
    }

    /// The items given: right, carried forward and wrong ones.
    fn given(&self) -> usize {
        let wrong = self
            .entries
            .iter()
            .filter(|e| matches!(e.verdict, Verdict::Incorrect | Verdict::Invalid))
            .count();
        self.right + self.carried + wrong
    }

    /// The marks out of `max`, in halves: a matrix loses `per_entry` per wrong entry; any
    /// other part earns max x (right + share x carried) / items, out of the items given
    /// when more were given (a list padded with guesses), rounded down to a half but never
    /// to nothing when some item earns marks, and never full marks unless right.
    pub(crate) fn marks(&self, max: f64, per_entry: f64, share: f64) -> f64 {
        if self.unmarkable || self.items == 0 || max <= 0.0 {
            return 0.0;
        }
        let earned = if self.per_entry {
            (max - per_entry * self.wrong as f64).max(0.0)
        } else {
            let of = self.items.max(self.given()) as f64;
            max * (self.right as f64 + share * self.carried as f64) / of
        };
        let mut halves = (2.0 * earned + 1e-9).floor() / 2.0;
        if earned > 0.0 && halves == 0.0 {
            halves = 0.5_f64.min(max);
        }
        if self.verdict() != Verdict::Correct {
            halves = halves.min((max - 0.5).max(0.0));
        }
        halves
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn list(items: usize, right: usize, carried: usize) -> Outcome {
        let mut o = Outcome::of(items);
        o.right = right;
        for _ in 0..carried {
            o.carried_entry(Place::mode(1, Some(1)), String::new(), "x", "[M]");
        }
        o
    }

    #[test]
    fn marks_come_in_halves_and_never_round_up_to_full() {
        // all carried forward: half marks, never full
        assert_eq!(list(1, 0, 1).marks(1.0, 1.0, 0.5), 0.5);
        assert_eq!(list(1, 0, 1).marks(1.0, 1.0, 1.0), 0.5);
        // two of three modal masses right, one wrong: half of one mark
        let mut o = list(3, 2, 0);
        o.entry(
            Place::mode(3, Some(3)),
            Verdict::Incorrect,
            "m".into(),
            "2*m",
            vec![],
        );
        assert_eq!(
            (o.verdict(), o.marks(1.0, 1.0, 0.5)),
            (Verdict::Incorrect, 0.5)
        );
        // two right and one carried of three, three marks: 2.5
        assert_eq!(list(3, 2, 1).marks(3.0, 1.0, 0.5), 2.5);
        // all right: full marks
        assert_eq!(list(3, 3, 0).marks(3.0, 1.0, 0.5), 3.0);
        // one of five right on one mark: its share is never nothing
        let mut o = list(5, 1, 0);
        for k in 0..4 {
            o.entry(
                Place::mode(k + 2, Some(k + 2)),
                Verdict::Incorrect,
                "1".into(),
                "2",
                vec![],
            );
        }
        assert_eq!(o.marks(1.0, 1.0, 0.5), 0.5);
    }

    #[test]
    fn a_matrix_loses_marks_per_wrong_entry() {
        let mut o = Outcome::of(4);
        o.per_entry = true;
        o.right = 3;
        o.wrong = 1;
        o.entry(
            Place::Entry { row: 1, col: 1 },
            Verdict::Incorrect,
            "2*m".into(),
            "m",
            vec![],
        );
        assert_eq!(o.marks(2.0, 1.0, 0.5), 1.0);
        assert_eq!(o.marks(2.0, 0.25, 0.5), 1.5, "never full unless right");
    }
}
