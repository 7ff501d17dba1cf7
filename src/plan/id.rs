//! Typed indices into the plan's tables: an [`Id`] names one element of a `Vec<T>` of
//! the plan (an input, an output, a term, a rule, a block), an [`Ids`] a run of them, and
//! a [`Slot`] one `f64` of the evaluator's scratch. Each is a `u32` underneath, so the
//! plan stays flat and small; the type keeps a term's number from indexing the rules.
//!
//! A table is indexed by its own ids only (`plan.terms[term]`, `&plan.rules[block.rules]`);
//! an array beside a table (per term, per output) by [`Id::index`] or [`Ids::range`].
//! A table of plain numbers (an output's unclipped moments, its triples of terms) is
//! typed by its element only, so its runs keep their bounds together but can index any
//! array of that element.

use std::fmt;
use std::hash::{Hash, Hasher};
use std::marker::PhantomData;
use std::ops::{Index, IndexMut, Range};

/// A slot: one `f64` of the evaluator's scratch, by its index.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord, Default)]
#[cfg_attr(
    feature = "serde-internals",
    derive(serde::Serialize),
    serde(transparent)
)]
pub struct Slot(pub(crate) u32);

impl Slot {
    /// Its index in the scratch.
    #[inline(always)]
    pub fn index(self) -> usize {
        self.0 as usize
    }
}

/// The listing's and the emitters' number of a slot.
impl fmt::Display for Slot {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        self.0.fmt(f)
    }
}

/// The index of one `T` in the plan's table of them.
pub struct Id<T> {
    raw: u32,
    of: PhantomData<fn() -> T>,
}

impl<T> Id<T> {
    /// The id of element `index`; a table of 2³² elements or more is a bug.
    #[inline(always)]
    pub(crate) fn new(index: usize) -> Self {
        let raw = u32::try_from(index).expect("a plan table of under 2³² elements");
        Id {
            raw,
            of: PhantomData,
        }
    }

    /// The id of element `index` of a run, whose end [`Ids::new`] checked.
    #[inline(always)]
    fn in_run(index: usize) -> Self {
        Id {
            raw: index as u32,
            of: PhantomData,
        }
    }

    /// Its position in its table.
    #[inline(always)]
    pub fn index(self) -> usize {
        self.raw as usize
    }

    /// Its number, as listings and emitted code print it.
    #[inline(always)]
    pub(crate) fn raw(self) -> u32 {
        self.raw
    }
}

impl<T> Clone for Id<T> {
    fn clone(&self) -> Self {
        *self
    }
}

impl<T> Copy for Id<T> {}

/// The first element's id, for records whose field is unused (a behaviour's conclusion
/// names no term; a conclusion to no dense output has no [`Fire`](super::Fire)).
impl<T> Default for Id<T> {
    fn default() -> Self {
        Id::new(0)
    }
}

impl<T> PartialEq for Id<T> {
    fn eq(&self, other: &Self) -> bool {
        self.raw == other.raw
    }
}

impl<T> Eq for Id<T> {}

impl<T> PartialOrd for Id<T> {
    fn partial_cmp(&self, other: &Self) -> Option<std::cmp::Ordering> {
        Some(self.cmp(other))
    }
}

impl<T> Ord for Id<T> {
    fn cmp(&self, other: &Self) -> std::cmp::Ordering {
        self.raw.cmp(&other.raw)
    }
}

impl<T> Hash for Id<T> {
    fn hash<H: Hasher>(&self, state: &mut H) {
        self.raw.hash(state)
    }
}

impl<T> fmt::Debug for Id<T> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        self.raw.fmt(f)
    }
}

/// The listing's and the emitters' number of an id.
impl<T> fmt::Display for Id<T> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        self.raw.fmt(f)
    }
}

#[cfg(feature = "serde-internals")]
impl<T> serde::Serialize for Id<T> {
    fn serialize<S: serde::Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        s.serialize_u32(self.raw)
    }
}

/// A run of consecutive ids `[start, end)`: a variable's terms, a block's rules, an
/// output's pairs. `Copy`, unlike `Range`, and iterated by value.
pub struct Ids<T> {
    start: u32,
    end: u32,
    of: PhantomData<fn() -> T>,
}

impl<T> Ids<T> {
    /// The ids from `start` up to, not including, `end`.
    pub(crate) fn new(start: usize, end: usize) -> Self {
        assert!(start <= end && u32::try_from(end).is_ok(), "a run of ids");
        Ids {
            start: start as u32,
            end: end as u32,
            of: PhantomData,
        }
    }

    /// The ids from `start` to the end of `table`: what a pass pushed since `start`.
    pub(crate) fn since(start: usize, table: &[T]) -> Self {
        Ids::new(start, table.len())
    }

    /// The first id; the end, where the run is empty.
    #[inline(always)]
    pub fn first(self) -> Id<T> {
        Id::in_run(self.start as usize)
    }

    /// The first id's number and the end's, as back ends write a run.
    pub(crate) fn bounds(self) -> (u32, u32) {
        (self.start, self.end)
    }

    /// The positions in the table, for an array beside it.
    #[inline(always)]
    pub fn range(self) -> Range<usize> {
        self.start as usize..self.end as usize
    }

    #[inline(always)]
    pub fn len(self) -> usize {
        (self.end - self.start) as usize
    }

    #[inline(always)]
    pub fn is_empty(self) -> bool {
        self.start == self.end
    }

    pub fn contains(self, id: Id<T>) -> bool {
        (self.start..self.end).contains(&id.raw)
    }

    /// Where `id` lies in the run, from 0: a term's number within its variable.
    #[inline(always)]
    pub fn offset(self, id: Id<T>) -> usize {
        assert!(self.contains(id), "an id of the run");
        (id.raw - self.start) as usize
    }

    /// The `k`-th id of the run.
    #[inline(always)]
    pub fn nth(self, k: usize) -> Id<T> {
        assert!(k < self.len(), "an id of the run");
        Id::in_run(self.start as usize + k)
    }

    pub fn iter(self) -> impl DoubleEndedIterator<Item = Id<T>> + ExactSizeIterator {
        self.into_iter()
    }
}

impl<T> IntoIterator for Ids<T> {
    type Item = Id<T>;
    type IntoIter = std::iter::Map<Range<usize>, fn(usize) -> Id<T>>;

    fn into_iter(self) -> Self::IntoIter {
        self.range().map(Id::in_run as fn(usize) -> Id<T>)
    }
}

impl<T> Default for Ids<T> {
    fn default() -> Self {
        Ids::new(0, 0)
    }
}

impl<T> Clone for Ids<T> {
    fn clone(&self) -> Self {
        *self
    }
}

impl<T> Copy for Ids<T> {}

impl<T> PartialEq for Ids<T> {
    fn eq(&self, other: &Self) -> bool {
        (self.start, self.end) == (other.start, other.end)
    }
}

impl<T> Eq for Ids<T> {}

impl<T> fmt::Debug for Ids<T> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}..{}", self.start, self.end)
    }
}

#[cfg(feature = "serde-internals")]
impl<T> serde::Serialize for Ids<T> {
    fn serialize<S: serde::Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        (self.start..self.end).serialize(s)
    }
}

impl<T> Index<Id<T>> for [T] {
    type Output = T;

    #[inline(always)]
    fn index(&self, id: Id<T>) -> &T {
        &self[id.index()]
    }
}

impl<T> IndexMut<Id<T>> for [T] {
    #[inline(always)]
    fn index_mut(&mut self, id: Id<T>) -> &mut T {
        &mut self[id.index()]
    }
}

impl<T> Index<Id<T>> for Vec<T> {
    type Output = T;

    #[inline(always)]
    fn index(&self, id: Id<T>) -> &T {
        &self[id.index()]
    }
}

impl<T> IndexMut<Id<T>> for Vec<T> {
    #[inline(always)]
    fn index_mut(&mut self, id: Id<T>) -> &mut T {
        &mut self[id.index()]
    }
}

impl<T> Index<Ids<T>> for [T] {
    type Output = [T];

    #[inline(always)]
    fn index(&self, ids: Ids<T>) -> &[T] {
        &self[ids.range()]
    }
}

impl<T> Index<Ids<T>> for Vec<T> {
    type Output = [T];

    #[inline(always)]
    fn index(&self, ids: Ids<T>) -> &[T] {
        &self[ids.range()]
    }
}
