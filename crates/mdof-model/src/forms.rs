//! A quantity as a solution knows it, three ways: in the parameters (a closed form), exactly
//! at the parameter values, and in floating point. Modes, the frequency equation, receptances
//! and participation factors are each one of these.

/// A quantity in the parameters, exactly at the values, and in numbers; each where it exists.
#[derive(Clone, Debug, PartialEq)]
pub struct Forms<S, N> {
    /// In the parameters, where there is a closed form.
    pub symbolic: Option<S>,
    /// Exactly, with the parameter values substituted (a number, possibly with pi and surds).
    pub at_values: Option<S>,
    /// In floating point, where every parameter it needs has a value.
    pub numeric: Option<N>,
}

impl<S, N> Default for Forms<S, N> {
    fn default() -> Self {
        Forms {
            symbolic: None,
            at_values: None,
            numeric: None,
        }
    }
}

impl<S, N> Forms<S, N> {
    /// The exact form to show: in the parameters where there is one, else at the values.
    pub fn exact(&self) -> Option<&S> {
        self.symbolic.as_ref().or(self.at_values.as_ref())
    }
}
