//! Bounds-checked accessor decoding. The `gltf` crate's readers trust offsets and lengths
//! (they can panic or silently return fewer elements on a short buffer), so every read here is
//! range-checked first and a failure names the accessor, buffer view or buffer.

use gltf::accessor::{DataType, Dimensions};

use super::Ctx;
use crate::Result;

/// Upper bound on the element count of an accessor without a buffer view (all zeros, possibly
/// patched by sparse values): such a count costs memory without any bytes backing it.
const MAX_IMPLICIT_ELEMENTS: usize = 1 << 26;

impl<'a> Ctx<'a> {
    /// The bytes of a buffer view, checked against its buffer.
    fn view_bytes(&self, view: &gltf::buffer::View) -> Result<&'a [u8]> {
        let b = view.buffer().index();
        let element = format!("bufferViews[{}]", view.index());
        let buf: &'a [u8] = self
            .buffers
            .get(b)
            .ok_or_else(|| self.bad(&element, format!("buffer {b} does not exist")))?;
        let (start, len) = (view.offset(), view.length());
        start
            .checked_add(len)
            .and_then(|end| buf.get(start..end))
            .ok_or_else(|| {
                self.bad(
                    &element,
                    format!(
                        "bytes {start}..{} lie outside buffer {b} ({} bytes)",
                        start.saturating_add(len),
                        buf.len()
                    ),
                )
            })
    }

    /// The bytes of `count` elements of `size` bytes, `stride` apart, `offset` bytes into a
    /// view; returns them with the effective stride.
    fn strided(
        &self,
        view: &gltf::buffer::View,
        offset: usize,
        count: usize,
        size: usize,
        stride: Option<usize>,
        element: &str,
    ) -> Result<(&'a [u8], usize)> {
        let bytes = self.view_bytes(view)?;
        let stride = stride.unwrap_or(size);
        if stride < size {
            return Err(self.bad(
                element,
                format!(
                    "byteStride {stride} of buffer view {} is smaller than the element size {size}",
                    view.index()
                ),
            ));
        }
        if count == 0 {
            return Ok((&[], stride));
        }
        let end = (count - 1)
            .checked_mul(stride)
            .and_then(|n| n.checked_add(size))
            .and_then(|n| n.checked_add(offset));
        match end {
            Some(end) if end <= bytes.len() => Ok((&bytes[offset..end], stride)),
            _ => Err(self.bad(
                element,
                format!(
                    "{count} elements of {size} bytes (stride {stride}) from byte {offset} do not \
                     fit in buffer view {} ({} bytes)",
                    view.index(),
                    bytes.len()
                ),
            )),
        }
    }

    /// Decodes every element of an accessor (dense part, then sparse substitutions).
    fn read_accessor<T: Copy>(
        &self,
        acc: &gltf::Accessor,
        element: &str,
        zero: T,
        decode: &dyn Fn(&[u8]) -> T,
    ) -> Result<Vec<T>> {
        let count = acc.count();
        let size = acc.size();
        let mut out: Vec<T> = match acc.view() {
            Some(view) => {
                let (bytes, stride) =
                    self.strided(&view, acc.offset(), count, size, view.stride(), element)?;
                (0..count)
                    .map(|i| decode(&bytes[i * stride..i * stride + size]))
                    .collect()
            }
            None => {
                if count > MAX_IMPLICIT_ELEMENTS {
                    return Err(self.bad(
                        element,
                        format!("count {count} without a bufferView is implausibly large"),
                    ));
                }
                vec![zero; count]
            }
        };
        if let Some(sparse) = acc.sparse() {
            let n = sparse.count();
            if n > count {
                return Err(self.bad(
                    element,
                    format!("sparse count {n} exceeds the accessor count {count}"),
                ));
            }
            let indices = sparse.indices();
            let isize_ = indices.index_type().size();
            let (ib, _) =
                self.strided(&indices.view(), indices.offset(), n, isize_, None, element)?;
            let values = sparse.values();
            let (vb, _) = self.strided(&values.view(), values.offset(), n, size, None, element)?;
            for k in 0..n {
                let target = read_uint(&ib[k * isize_..(k + 1) * isize_]) as usize;
                let slot = out.get_mut(target).ok_or_else(|| {
                    self.bad(
                        element,
                        format!("sparse index {target} is out of range (count {count})"),
                    )
                })?;
                *slot = decode(&vb[k * size..(k + 1) * size]);
            }
        }
        Ok(out)
    }

    /// A float vector attribute of `N` components; integer types are read per `normalized`.
    pub(super) fn read_vecs<const N: usize>(
        &self,
        acc: &gltf::Accessor,
        element: &str,
    ) -> Result<Vec<[f32; N]>> {
        let want = match N {
            2 => Dimensions::Vec2,
            3 => Dimensions::Vec3,
            _ => Dimensions::Vec4,
        };
        if acc.dimensions() != want {
            return Err(self.bad(
                element,
                format!("type is {:?}, expected {want:?}", acc.dimensions()),
            ));
        }
        let comp = component_reader(acc.data_type(), acc.normalized());
        let step = acc.data_type().size();
        self.read_accessor(acc, element, [0.0; N], &|b: &[u8]| {
            std::array::from_fn(|k| comp(&b[k * step..(k + 1) * step]))
        })
    }

    /// An index accessor: SCALAR of unsigned bytes, shorts or ints.
    pub(super) fn read_indices(&self, acc: &gltf::Accessor, element: &str) -> Result<Vec<u32>> {
        if acc.dimensions() != Dimensions::Scalar
            || !matches!(
                acc.data_type(),
                DataType::U8 | DataType::U16 | DataType::U32
            )
        {
            return Err(self.bad(
                element,
                format!(
                    "indices must be SCALAR unsigned integers, found {:?} {:?}",
                    acc.dimensions(),
                    acc.data_type()
                ),
            ));
        }
        self.read_accessor(acc, element, 0, &read_uint)
    }
}

/// Little-endian unsigned integer of 1, 2 or 4 bytes.
fn read_uint(b: &[u8]) -> u32 {
    match *b {
        [x] => u32::from(x),
        [x, y] => u32::from(u16::from_le_bytes([x, y])),
        [x, y, z, w] => u32::from_le_bytes([x, y, z, w]),
        _ => 0,
    }
}

/// Decoder of one component to f32, with glTF's normalisation rules for integers.
fn component_reader(ty: DataType, normalized: bool) -> fn(&[u8]) -> f32 {
    fn f32_(b: &[u8]) -> f32 {
        f32::from_le_bytes([b[0], b[1], b[2], b[3]])
    }
    fn u8_(b: &[u8]) -> f32 {
        f32::from(b[0])
    }
    fn u8n(b: &[u8]) -> f32 {
        f32::from(b[0]) / 255.0
    }
    fn i8_(b: &[u8]) -> f32 {
        f32::from(b[0] as i8)
    }
    fn i8n(b: &[u8]) -> f32 {
        (f32::from(b[0] as i8) / 127.0).max(-1.0)
    }
    fn u16_(b: &[u8]) -> f32 {
        f32::from(u16::from_le_bytes([b[0], b[1]]))
    }
    fn u16n(b: &[u8]) -> f32 {
        f32::from(u16::from_le_bytes([b[0], b[1]])) / 65535.0
    }
    fn i16_(b: &[u8]) -> f32 {
        f32::from(i16::from_le_bytes([b[0], b[1]]))
    }
    fn i16n(b: &[u8]) -> f32 {
        (f32::from(i16::from_le_bytes([b[0], b[1]])) / 32767.0).max(-1.0)
    }
    fn u32_(b: &[u8]) -> f32 {
        u32::from_le_bytes([b[0], b[1], b[2], b[3]]) as f32
    }
    match (ty, normalized) {
        (DataType::F32, _) => f32_,
        (DataType::U8, false) => u8_,
        (DataType::U8, true) => u8n,
        (DataType::I8, false) => i8_,
        (DataType::I8, true) => i8n,
        (DataType::U16, false) => u16_,
        (DataType::U16, true) => u16n,
        (DataType::I16, false) => i16_,
        (DataType::I16, true) => i16n,
        (DataType::U32, _) => u32_,
    }
}
