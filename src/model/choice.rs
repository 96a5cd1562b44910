//! Named choices (the profile, planning, formulation ... options): each enum is
//! declared once with the names it has in JSON, on the command line and in the page,
//! and reads only those names (not serde's map form `{"sine": null}`).

use std::fmt;

use serde::de::{self, Visitor};

/// Longest quoted input a message repeats (docs/model.md §2, "Limits"; a 50 MB
/// value must not come back as a 50 MB message).
pub const QUOTE_LIMIT: usize = 80;

/// `text` cut to [`QUOTE_LIMIT`] characters, with an ellipsis when cut.
pub fn cut(text: &str) -> String {
    match text.char_indices().nth(QUOTE_LIMIT) {
        Some((end, _)) => format!("{}...", &text[..end]),
        None => text.to_string(),
    }
}

/// An enum whose options are known by name.
pub trait Choice: Sized + Copy + 'static {
    /// What the options choose, for messages (e.g. "joint motion profile").
    const WHAT: &'static str;
    /// Every option with its name, in display order.
    const ALL: &'static [(Self, &'static str)];
    /// The option names, in display order.
    const NAMES: &'static [&'static str];

    /// The name of this option.
    fn name(self) -> &'static str;

    /// The option of a name, if it is one.
    fn from_name(name: &str) -> Option<Self> {
        Self::ALL.iter().find(|(_, n)| *n == name).map(|(v, _)| *v)
    }
}

/// Reads the index of one of `names` from a string only. Not generic over the
/// [`Choice`], so that one copy of it serves every choice.
pub(crate) struct NameVisitor(pub(crate) &'static [&'static str]);

impl<'de> Visitor<'de> for NameVisitor {
    type Value = usize;

    fn expecting(&self, f: &mut fmt::Formatter) -> fmt::Result {
        write!(f, "one of ")?;
        for (i, name) in self.0.iter().enumerate() {
            write!(f, "{}`{name}`", if i > 0 { ", " } else { "" })?;
        }
        Ok(())
    }

    fn visit_str<E: de::Error>(self, v: &str) -> Result<usize, E> {
        self.0.iter().position(|name| *name == v).ok_or_else(|| E::unknown_variant(&cut(v), self.0))
    }
}

/// The option at `index` of a [`Choice`]'s names, as [`NameVisitor`] read it.
pub(crate) fn nth_choice<T: Choice, E: de::Error>(index: usize) -> Result<T, E> {
    T::ALL.get(index).map(|(option, _)| *option).ok_or_else(|| E::custom("no such option"))
}

/// Declares a [`Choice`] enum with serde that writes and reads exactly its names.
macro_rules! choice {
    (
        $(#[$meta:meta])*
        $name:ident ($what:literal) {
            $( $(#[$vmeta:meta])* $variant:ident = $text:literal ),+ $(,)?
        }
    ) => {
        $(#[$meta])*
        #[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
        pub enum $name {
            $( $(#[$vmeta])* $variant ),+
        }

        impl $crate::model::choice::Choice for $name {
            const WHAT: &'static str = $what;
            const ALL: &'static [($name, &'static str)] = &[$( ($name::$variant, $text) ),+];
            const NAMES: &'static [&'static str] = &[$( $text ),+];

            fn name(self) -> &'static str {
                match self {
                    $( $name::$variant => $text ),+
                }
            }
        }

        impl serde::Serialize for $name {
            fn serialize<S: serde::Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
                s.serialize_str($crate::model::choice::Choice::name(*self))
            }
        }

        impl<'de> serde::Deserialize<'de> for $name {
            fn deserialize<D: serde::Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
                let index = d.deserialize_str($crate::model::choice::NameVisitor(
                    <$name as $crate::model::choice::Choice>::NAMES,
                ))?;
                $crate::model::choice::nth_choice(index)
            }
        }

        impl std::fmt::Display for $name {
            fn fmt(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
                f.write_str($crate::model::choice::Choice::name(*self))
            }
        }
    };
}

pub(crate) use choice;

#[cfg(test)]
mod tests {
    use super::cut;

    #[test]
    fn cut_keeps_short_text_and_cuts_long_text_at_a_character_boundary() {
        assert_eq!(cut("sine"), "sine");
        let long = "é".repeat(100);
        let short = cut(&long);
        assert_eq!(short.chars().count(), 83);
        assert!(short.ends_with("..."));
    }
}
