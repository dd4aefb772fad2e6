//! [`CmmError`]: the concrete error of the memories in this crate.

use core::fmt;

use crate::image::{Error, ErrorKind};

/// What went wrong in a call on a [`CmmBase`](crate::CmmBase) memory.
///
/// Each variant carries the offending lengths or values; [`kind`](CmmError::kind) (and
/// [`Error::kind`]) maps it to the portable [`ErrorKind`] of the
/// [`InternalImage`](crate::InternalImage) contract.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
#[non_exhaustive]
pub enum CmmError {
    /// An input (motive, cue) pattern's length differs from the memory's number of inputs.
    InputLength {
        /// The memory's number of inputs.
        expected: usize,
        /// The length of the pattern that was given (for word patterns: 64 × its word count).
        found: usize,
    },
    /// An output (context) pattern's length differs from the memory's number of outputs.
    OutputLength {
        /// The memory's number of outputs.
        expected: usize,
        /// The length of the pattern that was given (for word patterns: 64 × its word count).
        found: usize,
    },
    /// A caller-provided buffer (sums) has the wrong length.
    BufferLength {
        /// The length the buffer must have (the memory's number of outputs).
        expected: usize,
        /// The buffer's length.
        found: usize,
    },
    /// Two memories that must share a shape (e.g. in [`merge`](crate::CmmBase::merge)) do not.
    ShapeMismatch {
        /// This memory's shape, (inputs, outputs).
        expected: (usize, usize),
        /// The other memory's shape, (inputs, outputs).
        found: (usize, usize),
    },
    /// A bit address (input row, output column) lies outside the memory.
    IndexOutOfRange {
        /// The input (row) index asked for.
        input: usize,
        /// The output (column) index asked for.
        output: usize,
        /// The memory's shape, (inputs, outputs).
        shape: (usize, usize),
    },
    /// A signed cue holds a value outside {−1, 0, +1}.
    InvalidCue {
        /// Position of the first bad value in the cue.
        index: usize,
        /// The bad value.
        value: i8,
    },
    /// The requested shape needs more words than the fixed storage holds (or than `usize` can
    /// count, or than a heap `Cmm` may ask for).
    Capacity {
        /// Requested number of inputs.
        inputs: usize,
        /// Requested number of outputs.
        outputs: usize,
        /// Words the shape needs (`inputs × ⌈outputs / 64⌉`; `usize::MAX` on overflow).
        needed_words: usize,
        /// Words the storage holds. For a heap `Cmm`: `MAX_HEAP_WORDS`, the most a `Vec`
        /// may hold.
        capacity_words: usize,
    },
    /// A heap `Cmm`'s words are within `MAX_HEAP_WORDS` but the allocator refused them (more
    /// than the machine's memory). Its [`kind`](CmmError::kind) is
    /// [`ErrorKind::Capacity`], as for [`Capacity`](CmmError::Capacity).
    Allocation {
        /// Requested number of inputs.
        inputs: usize,
        /// Requested number of outputs.
        outputs: usize,
        /// Words the shape needs, which could not be allocated.
        needed_words: usize,
    },
    /// A shape with zero inputs or zero outputs was requested.
    EmptyShape {
        /// Requested number of inputs.
        inputs: usize,
        /// Requested number of outputs.
        outputs: usize,
    },
    /// Raw words given to build a memory (a view, deserialization) are inconsistent with the
    /// shape: wrong count, or bits set beyond the last output of a row.
    BadWords {
        /// Words the shape needs.
        expected_words: usize,
        /// Words given.
        found_words: usize,
        /// First input row whose padding bits (beyond the last output) are set, if any.
        stray_bits_row: Option<usize>,
    },
}

impl CmmError {
    /// The portable kind (the same as [`Error::kind`], without importing the trait).
    pub const fn kind(&self) -> ErrorKind {
        match self {
            CmmError::InputLength { .. }
            | CmmError::OutputLength { .. }
            | CmmError::BufferLength { .. }
            | CmmError::ShapeMismatch { .. }
            | CmmError::IndexOutOfRange { .. } => ErrorKind::DimensionMismatch,
            CmmError::InvalidCue { .. } => ErrorKind::InvalidCue,
            CmmError::Capacity { .. } | CmmError::Allocation { .. } => ErrorKind::Capacity,
            CmmError::EmptyShape { .. } => ErrorKind::EmptyShape,
            CmmError::BadWords { .. } => ErrorKind::Other,
        }
    }
}

impl Error for CmmError {
    fn kind(&self) -> ErrorKind {
        CmmError::kind(self)
    }
}

impl fmt::Display for CmmError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match *self {
            CmmError::InputLength { expected, found } => {
                write!(
                    f,
                    "input pattern has length {found}, the memory has {}",
                    Count(expected, "input")
                )
            }
            CmmError::OutputLength { expected, found } => {
                write!(
                    f,
                    "output pattern has length {found}, the memory has {}",
                    Count(expected, "output")
                )
            }
            CmmError::BufferLength { expected, found } => {
                write!(
                    f,
                    "buffer has length {found}, expected {expected} (one per output)"
                )
            }
            CmmError::ShapeMismatch { expected, found } => write!(
                f,
                "memory shapes differ: {}×{} vs {}×{}",
                expected.0, expected.1, found.0, found.1
            ),
            CmmError::IndexOutOfRange {
                input,
                output,
                shape,
            } => write!(
                f,
                "bit ({input}, {output}) lies outside the {}×{} memory",
                shape.0, shape.1
            ),
            CmmError::InvalidCue { index, value } => {
                write!(
                    f,
                    "signed cue value {value} at index {index} is outside {{-1, 0, +1}}"
                )
            }
            CmmError::Capacity {
                inputs,
                outputs,
                needed_words,
                capacity_words,
            } => write!(
                f,
                "a {inputs}×{outputs} memory needs {}, the storage holds {}",
                Count(needed_words, "word"),
                Count(capacity_words, "word")
            ),
            CmmError::Allocation {
                inputs,
                outputs,
                needed_words,
            } => write!(
                f,
                "a {inputs}×{outputs} memory needs {}: the heap allocation failed",
                Count(needed_words, "word")
            ),
            CmmError::EmptyShape { inputs, outputs } => {
                write!(
                    f,
                    "a {inputs}×{outputs} memory is empty: inputs and outputs must be ≥ 1"
                )
            }
            CmmError::BadWords {
                expected_words,
                found_words,
                stray_bits_row,
            } => {
                write!(
                    f,
                    "got {}, the shape needs {expected_words}",
                    Count(found_words, "word")
                )?;
                if let Some(row) = stray_bits_row {
                    write!(f, "; row {row} has bits set beyond the last output")?;
                }
                Ok(())
            }
        }
    }
}

impl core::error::Error for CmmError {}

/// `n` and `noun`, plural unless `n` is 1: "1 word", "2 words".
struct Count(usize, &'static str);

impl fmt::Display for Count {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let s = if self.0 == 1 { "" } else { "s" };
        write!(f, "{} {}{s}", self.0, self.1)
    }
}
