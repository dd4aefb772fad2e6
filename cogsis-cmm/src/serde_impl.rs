//! serde support: a memory is the struct `{ inputs, outputs, words }` with `words` the
//! row-major words in use (see [`CmmBase::as_words`]). Deserializing checks the shape, the word
//! count, the padding bits and, for [`FixedCmm`], the capacity, so a corrupt or hostile
//! document gives an error, never a bad memory. Works without `alloc` for `FixedCmm`.

use core::fmt;
use core::marker::PhantomData;

use serde::de::{self, DeserializeSeed, MapAccess, SeqAccess, Visitor};
use serde::ser::SerializeStruct;
use serde::{Deserialize, Deserializer, Serialize, Serializer};

use crate::cmm::{CmmBase, FixedCmm};
use crate::storage::Storage;

const FIELDS: &[&str] = &["inputs", "outputs", "words"];

impl<S: Storage> Serialize for CmmBase<S> {
    fn serialize<Z: Serializer>(&self, serializer: Z) -> Result<Z::Ok, Z::Error> {
        let mut s = serializer.serialize_struct("Cmm", 3)?;
        s.serialize_field("inputs", &self.inputs())?;
        s.serialize_field("outputs", &self.outputs())?;
        s.serialize_field("words", self.as_words())?;
        s.end()
    }
}

/// A growable word buffer to deserialize into: fixed array or `Vec`.
trait WordBuf: Sized {
    fn empty() -> Self;
    /// Appends a word; `false` when full.
    fn push(&mut self, w: u64) -> bool;
    fn filled(&self) -> &[u64];
    fn into_memory(self, inputs: usize, outputs: usize) -> Result<Self::Memory, crate::CmmError>;
    type Memory;
}

struct FixedBuf<const W: usize> {
    words: [u64; W],
    len: usize,
}

impl<const W: usize> WordBuf for FixedBuf<W> {
    type Memory = FixedCmm<W>;
    fn empty() -> Self {
        Self {
            words: [0; W],
            len: 0,
        }
    }
    fn push(&mut self, w: u64) -> bool {
        match self.words.get_mut(self.len) {
            Some(slot) => {
                *slot = w;
                self.len += 1;
                true
            }
            None => false,
        }
    }
    fn filled(&self) -> &[u64] {
        self.words.get(..self.len).unwrap_or(&[])
    }
    fn into_memory(self, inputs: usize, outputs: usize) -> Result<FixedCmm<W>, crate::CmmError> {
        let view = crate::CmmView::from_words(inputs, outputs, self.filled())?;
        FixedCmm::<W>::from_memory(&view)
    }
}

#[cfg(feature = "alloc")]
impl WordBuf for alloc::vec::Vec<u64> {
    type Memory = crate::Cmm;
    fn empty() -> Self {
        alloc::vec::Vec::new()
    }
    fn push(&mut self, w: u64) -> bool {
        alloc::vec::Vec::push(self, w);
        true
    }
    fn filled(&self) -> &[u64] {
        self
    }
    fn into_memory(self, inputs: usize, outputs: usize) -> Result<crate::Cmm, crate::CmmError> {
        crate::Cmm::from_raw_words(inputs, outputs, self)
    }
}

struct WordsSeed<'a, B>(&'a mut B);

impl<'de, B: WordBuf> DeserializeSeed<'de> for WordsSeed<'_, B> {
    type Value = ();
    fn deserialize<D: Deserializer<'de>>(self, d: D) -> Result<(), D::Error> {
        d.deserialize_seq(self)
    }
}

impl<'de, B: WordBuf> Visitor<'de> for WordsSeed<'_, B> {
    type Value = ();
    fn expecting(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str("a sequence of u64 words")
    }
    fn visit_seq<A: SeqAccess<'de>>(self, mut seq: A) -> Result<(), A::Error> {
        while let Some(w) = seq.next_element::<u64>()? {
            if !self.0.push(w) {
                return Err(de::Error::custom("more words than the memory's capacity"));
            }
        }
        Ok(())
    }
}

struct MemoryVisitor<B>(PhantomData<B>);

#[derive(Deserialize)]
#[serde(field_identifier, rename_all = "lowercase")]
enum Field {
    Inputs,
    Outputs,
    Words,
}

impl<'de, B: WordBuf> Visitor<'de> for MemoryVisitor<B> {
    type Value = B::Memory;
    fn expecting(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str("a CMM struct { inputs, outputs, words }")
    }
    fn visit_seq<A: SeqAccess<'de>>(self, mut seq: A) -> Result<B::Memory, A::Error> {
        let inputs: usize = seq
            .next_element()?
            .ok_or_else(|| de::Error::invalid_length(0, &self))?;
        let outputs: usize = seq
            .next_element()?
            .ok_or_else(|| de::Error::invalid_length(1, &self))?;
        let mut buf = B::empty();
        seq.next_element_seed(WordsSeed(&mut buf))?
            .ok_or_else(|| de::Error::invalid_length(2, &self))?;
        buf.into_memory(inputs, outputs).map_err(de::Error::custom)
    }
    fn visit_map<A: MapAccess<'de>>(self, mut map: A) -> Result<B::Memory, A::Error> {
        let (mut inputs, mut outputs, mut words) = (None, None, false);
        let mut buf = B::empty();
        while let Some(key) = map.next_key::<Field>()? {
            match key {
                Field::Inputs => {
                    if inputs.replace(map.next_value::<usize>()?).is_some() {
                        return Err(de::Error::duplicate_field("inputs"));
                    }
                }
                Field::Outputs => {
                    if outputs.replace(map.next_value::<usize>()?).is_some() {
                        return Err(de::Error::duplicate_field("outputs"));
                    }
                }
                Field::Words => {
                    if words {
                        return Err(de::Error::duplicate_field("words"));
                    }
                    words = true;
                    map.next_value_seed(WordsSeed(&mut buf))?;
                }
            }
        }
        let inputs = inputs.ok_or_else(|| de::Error::missing_field("inputs"))?;
        let outputs = outputs.ok_or_else(|| de::Error::missing_field("outputs"))?;
        if !words {
            return Err(de::Error::missing_field("words"));
        }
        buf.into_memory(inputs, outputs).map_err(de::Error::custom)
    }
}

impl<'de, const W: usize> Deserialize<'de> for CmmBase<[u64; W]> {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        d.deserialize_struct("Cmm", FIELDS, MemoryVisitor::<FixedBuf<W>>(PhantomData))
    }
}

#[cfg(feature = "alloc")]
impl<'de> Deserialize<'de> for CmmBase<alloc::vec::Vec<u64>> {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        d.deserialize_struct(
            "Cmm",
            FIELDS,
            MemoryVisitor::<alloc::vec::Vec<u64>>(PhantomData),
        )
    }
}
