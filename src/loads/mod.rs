//! Loads the ship-handling textbook describes, computed: the anchor's holding force in wind and
//! current ([`anchor`](mod@anchor)) and the hull girder's bending on a wave and in still water ([`bending`]).

pub mod anchor;
pub mod bending;

pub use anchor::*;
