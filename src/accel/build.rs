//! Building the CWBVH from primitive boxes: obvhs's PLOC build and reinsertion pass, then its
//! BVH2 → CWBVH conversion run on the top subtrees in parallel.
//!
//! obvhs's own `build_cwbvh` runs the conversion on one thread, and on 1 M triangles that was
//! 0.56–0.64 s of a 0.97–1.06 s build (PLOC 0.33 s, reinsertion 0.07 s; measured with phase
//! timers, `fast` preset, 2 threads). Converting the subtrees under the top of the BVH2 on
//! rayon's pool and joining them under one root node we encode here splits that work across
//! the cores. The tree differs from a one-piece conversion only at the root: its children are
//! the top subtrees rather than what the conversion's cost model would have merged there.

use glam::{Vec3, Vec3A};
use obvhs::{
    aabb::Aabb,
    bvh2::Bvh2,
    cwbvh::{bvh2_to_cwbvh::Bvh2Converter, node::CwBvhNode, CwBvh},
    ploc::PlocBuilder,
    Boundable, BvhBuildParams,
};
use rayon::prelude::*;

/// Below this many primitives the conversion runs in one piece, as obvhs does it (the split
/// gains nothing measurable there, and small scenes keep obvhs's exact tree).
pub const SPLIT_MIN_PRIMITIVES: usize = 1 << 16;

/// How many subtrees the root joins (a CWBVH node has 8 child slots).
const SPLIT_WAYS: usize = 8;

/// Builds the CWBVH over `prims` with `params`, converting in parallel from
/// [`SPLIT_MIN_PRIMITIVES`] primitives on.
pub fn build_cwbvh<T: Boundable>(prims: &[T], params: BvhBuildParams) -> CwBvh {
    build_cwbvh_with(prims, params, prims.len() >= SPLIT_MIN_PRIMITIVES)
}

/// [`build_cwbvh`], choosing whether to convert the top subtrees in parallel.
pub fn build_cwbvh_with<T: Boundable>(prims: &[T], params: BvhBuildParams, split: bool) -> CwBvh {
    let aabbs = prims;
    if aabbs.is_empty() {
        return CwBvh::default();
    }
    let mut bvh2 = PlocBuilder::with_capacity(aabbs.len()).build(
        params.ploc_search_distance,
        aabbs,
        (0..aabbs.len() as u32).collect::<Vec<_>>(),
        params.sort_precision,
        params.search_depth_threshold,
    );
    obvhs::bvh2::reinsertion::ReinsertionOptimizer::default().run(
        &mut bvh2,
        params.reinsertion_batch_ratio,
        None,
    );
    let max_leaf = params.max_prims_per_leaf.clamp(1, 3);
    let top = if split { frontier(&bvh2) } else { vec![0] };
    if top.len() < 2 {
        return convert(&bvh2, max_leaf);
    }
    let parts: Vec<CwBvh> = top
        .par_iter()
        .map(|&root| convert(&subtree(&bvh2, root), max_leaf))
        .collect();
    let boxes: Vec<Aabb> = top.iter().map(|&i| *bvh2.nodes[i].aabb()).collect();
    join(*bvh2.nodes[0].aabb(), &boxes, parts)
}

/// obvhs's conversion of a whole BVH2 (`max_leaf` primitives per leaf at most).
fn convert(bvh2: &Bvh2, max_leaf: u32) -> CwBvh {
    let mut c = Bvh2Converter::new(bvh2, true, false);
    c.calculate_cost(max_leaf);
    c.convert_to_cwbvh();
    CwBvh {
        nodes: c.nodes,
        primitive_indices: c.primitive_indices,
        total_aabb: *bvh2.nodes[0].aabb(),
        exact_node_aabbs: None,
        uses_spatial_splits: false,
    }
}

/// Up to [`SPLIT_WAYS`] BVH2 nodes that together cover every primitive: the root, then
/// repeatedly the inner node of the largest surface area replaced by its two children.
fn frontier(bvh2: &Bvh2) -> Vec<usize> {
    let mut top = vec![0usize];
    while top.len() < SPLIT_WAYS {
        let Some((k, _)) = top
            .iter()
            .enumerate()
            .filter(|(_, &i)| !bvh2.nodes[i].is_leaf())
            .max_by(|a, b| {
                let area = |i: usize| bvh2.nodes[i].aabb().half_area();
                area(*a.1).total_cmp(&area(*b.1))
            })
        else {
            break;
        };
        let first = bvh2.nodes[top[k]].first_index as usize;
        top[k] = first;
        top.insert(k + 1, first + 1);
    }
    top
}

/// The subtree under `root` as a BVH2 of its own, with its own primitive index list holding
/// the original primitive indices.
fn subtree(bvh2: &Bvh2, root: usize) -> Bvh2 {
    let mut nodes = vec![bvh2.nodes[root]];
    let mut prims = Vec::new();
    // (old index, new index) of nodes whose links still point into `bvh2`.
    let mut todo = vec![(root, 0usize)];
    while let Some((old, new)) = todo.pop() {
        let n = &bvh2.nodes[old];
        if n.is_leaf() {
            let first = prims.len() as u32;
            let (a, b) = (
                n.first_index as usize,
                (n.first_index + n.prim_count) as usize,
            );
            prims.extend_from_slice(&bvh2.primitive_indices[a..b]);
            nodes[new].first_index = first;
        } else {
            let c = n.first_index as usize;
            let at = nodes.len();
            nodes.push(bvh2.nodes[c]);
            nodes.push(bvh2.nodes[c + 1]);
            nodes[new].first_index = at as u32;
            todo.push((c, at));
            todo.push((c + 1, at + 1));
        }
    }
    Bvh2 {
        nodes,
        primitive_indices: prims,
        ..Default::default()
    }
}

/// One CWBVH whose root has the roots of `parts` (with boxes `boxes`) as its internal
/// children; `total` bounds them all.
fn join(total: Aabb, boxes: &[Aabb], parts: Vec<CwBvh>) -> CwBvh {
    let k = parts.len();
    debug_assert!(k <= SPLIT_WAYS && k == boxes.len());
    let slots = octant_slots(&total, boxes);
    // Internal children are stored contiguously in slot order.
    let mut by_slot: Vec<usize> = (0..k).collect();
    by_slot.sort_by_key(|&j| slots[j]);

    let mut root = CwBvhNode {
        p: total.min.into(),
        child_base_idx: 1,
        primitive_base_idx: 0,
        ..Default::default()
    };
    let (e, scale) = quantization(&total);
    root.e = e;
    for (j, b) in boxes.iter().enumerate() {
        let s = slots[j];
        let lo = ((Vec3::from(b.min) - root.p) / scale).floor();
        let hi = ((Vec3::from(b.max) - root.p) / scale).ceil();
        let q = |x: f32| x.clamp(0.0, 255.0) as u8;
        root.child_min_x[s] = q(lo.x);
        root.child_min_y[s] = q(lo.y);
        root.child_min_z[s] = q(lo.z);
        root.child_max_x[s] = q(hi.x);
        root.child_max_y[s] = q(hi.y);
        root.child_max_z[s] = q(hi.z);
        root.imask |= 1 << s;
        // Internal child: 001 in the high bits, 24 + slot in the low five.
        root.child_meta[s] = (24 + s as u8) | 0b0010_0000;
    }

    let total_nodes = 1 + parts.iter().map(|p| p.nodes.len()).sum::<usize>();
    let total_prims = parts
        .iter()
        .map(|p| p.primitive_indices.len())
        .sum::<usize>();
    let mut nodes = Vec::with_capacity(total_nodes);
    nodes.push(root);
    nodes.resize(1 + k, CwBvhNode::default());
    let mut prims = Vec::with_capacity(total_prims);
    // Each part's node 0 goes to 1 + its rank in slot order; its nodes 1.. follow the roots.
    let mut base = 1 + k;
    for (rank, &j) in by_slot.iter().enumerate() {
        let part = &parts[j];
        let prim_base = prims.len() as u32;
        let remap = |mut n: CwBvhNode| {
            // Children of any node come after it, so child_base_idx ≥ 1 in the part.
            n.child_base_idx = (base + n.child_base_idx as usize - 1) as u32;
            n.primitive_base_idx += prim_base;
            n
        };
        nodes[1 + rank] = remap(part.nodes[0]);
        nodes.extend(part.nodes[1..].iter().map(|&n| remap(n)));
        prims.extend_from_slice(&part.primitive_indices);
        base += part.nodes.len() - 1;
    }
    CwBvh {
        nodes,
        primitive_indices: prims,
        total_aabb: total,
        exact_node_aabbs: None,
        uses_spatial_splits: false,
    }
}

/// The per-axis power-of-two grid step of a node with box `b` (255 steps span it, rounded up
/// to a power of two), as the exponent byte the node stores and as a float.
fn quantization(b: &Aabb) -> ([u8; 3], Vec3) {
    let ext = Vec3::from(b.max - b.min).max(Vec3::splat(1e-20));
    let step = |x: f32| {
        let mut s = (x / 255.0).log2().ceil().exp2();
        // x / 255 was rounded: make sure 255 steps still span the extent.
        if s * 255.0 < x {
            s *= 2.0;
        }
        // A power of two: only exponent bits are set.
        ((s.to_bits() >> 23) as u8, s)
    };
    let (ex, sx) = step(ext.x);
    let (ey, sy) = step(ext.y);
    let (ez, sz) = step(ext.z);
    ([ex, ey, ez], Vec3::new(sx, sy, sz))
}

/// A child slot for each box: slot s (bits x, y, z of s set for negative directions) goes
/// to the child whose centre lies furthest along (±1, ±1, ±1), greedily, so that the
/// traversal's octant order visits near children first. Any assignment is correct; this one
/// only helps the order.
fn octant_slots(total: &Aabb, boxes: &[Aabb]) -> Vec<usize> {
    let c = total.center();
    let dir = |s: usize| {
        Vec3A::new(
            if s & 0b100 != 0 { -1.0 } else { 1.0 },
            if s & 0b010 != 0 { -1.0 } else { 1.0 },
            if s & 0b001 != 0 { -1.0 } else { 1.0 },
        )
    };
    let mut slot = vec![usize::MAX; boxes.len()];
    let mut used = [false; 8];
    for _ in 0..boxes.len() {
        let mut best: Option<(f32, usize, usize)> = None;
        for (j, b) in boxes.iter().enumerate() {
            if slot[j] != usize::MAX {
                continue;
            }
            let v = b.center() - c;
            for (s, &u) in used.iter().enumerate() {
                let cost = dir(s).dot(v);
                if !u && best.is_none_or(|b| cost < b.0) {
                    best = Some((cost, j, s));
                }
            }
        }
        let (_, j, s) = best.expect("8 slots for at most 8 boxes");
        slot[j] = s;
        used[s] = true;
    }
    slot
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sampling::Sampler;

    fn boxes(n: usize) -> Vec<Aabb> {
        let mut s = Sampler::new(0, 0, 7);
        (0..n)
            .map(|_| {
                let c = Vec3A::new(s.next_f32(), s.next_f32(), s.next_f32() * 0.1) * 10.0;
                let h = Vec3A::new(s.next_f32(), s.next_f32(), s.next_f32()) * 0.05;
                Aabb::new(c - h, c + h)
            })
            .collect()
    }

    /// The joined tree passes obvhs's own validation (every node and primitive reached once,
    /// every child box inside its parent's, every primitive inside its leaf's box) and holds
    /// exactly the primitives a one-piece conversion holds.
    #[test]
    fn split_tree_is_valid_and_complete() {
        for n in [1, 2, 5, 9, 1000, 20_000] {
            let b = boxes(n);
            let params = crate::accel::default_build_params();
            let split = build_cwbvh_with(&b, params, true);
            let whole = build_cwbvh_with(&b, params, false);
            let r = split.validate(&b, false);
            assert_eq!(r.discovered_primitives.len(), n, "n = {n}");
            let mut a = split.primitive_indices.clone();
            let mut w = whole.primitive_indices.clone();
            a.sort_unstable();
            w.sort_unstable();
            assert_eq!(a, w, "n = {n}");
            assert_eq!(a, (0..n as u32).collect::<Vec<_>>());
            if n >= 9 {
                assert_eq!(split.nodes[0].imask.count_ones(), SPLIT_WAYS as u32);
            }
        }
    }

    /// The root's quantized child boxes contain the children's exact boxes.
    #[test]
    fn root_boxes_are_conservative() {
        let b = boxes(5000);
        let t = build_cwbvh_with(&b, crate::accel::default_build_params(), true);
        let root = &t.nodes[0];
        for s in 0..8 {
            if root.imask & (1 << s) == 0 {
                continue;
            }
            let q = root.child_aabb(s);
            // Every primitive under the child lies inside the box the root stores for it.
            let mut stack = vec![root.child_node_index(s) as usize];
            while let Some(i) = stack.pop() {
                let n = &t.nodes[i];
                for c in 0..8 {
                    if n.is_child_empty(c) {
                        continue;
                    }
                    if n.is_leaf(c) {
                        let (first, count) = leaf_range(n, c);
                        for k in first..first + count {
                            let p = &b[t.primitive_indices[k] as usize];
                            assert!(q.min.cmple(p.min).all() && q.max.cmpge(p.max).all());
                        }
                    } else {
                        stack.push(n.child_node_index(c) as usize);
                    }
                }
            }
        }
    }

    fn leaf_range(n: &CwBvhNode, c: usize) -> (usize, usize) {
        let meta = n.child_meta[c];
        let offset = (meta & 0b1_1111) as usize;
        let count = (meta >> 5).count_ones() as usize;
        (n.primitive_base_idx as usize + offset, count)
    }
}
