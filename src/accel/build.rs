//! Building the CWBVH from primitive boxes: obvhs's PLOC build and reinsertion pass, then its
//! BVH2 → CWBVH conversion run on the top subtrees in parallel.
//!
//! obvhs's own `build_cwbvh` runs the conversion on one thread, and on 1 M triangles that was
//! 0.56–0.64 s of a 0.97–1.06 s build (PLOC 0.33 s, reinsertion 0.07 s; measured with phase
//! timers, `fast` preset, 2 threads). Here the BVH2 is cut into up to eight subtrees of
//! similar primitive counts, obvhs converts each on rayon's pool, and a root node encoded
//! here joins them. The tree differs from a one-piece conversion only at the root, whose
//! children the cut chooses instead of the conversion's cost model; the surface-area cost of
//! the two trees is within 3 % on `snell bench`'s mesh (1.95 against 1.90 for inner nodes,
//! leaves equal), and a test keeps it within 5 %.

use glam::{Vec3, Vec3A};
use obvhs::{
    aabb::Aabb,
    bvh2::{node::Bvh2Node, Bvh2},
    cwbvh::{bvh2_to_cwbvh::Bvh2Converter, node::CwBvhNode, CwBvh},
    ploc::{PlocBuilder, PlocSearchDistance},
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
pub fn build_cwbvh<T: Boundable + Sync>(prims: &[T], params: BvhBuildParams) -> CwBvh {
    build_cwbvh_with(prims, params, prims.len() >= SPLIT_MIN_PRIMITIVES)
}

/// [`build_cwbvh`], choosing whether to convert the top subtrees in parallel.
pub fn build_cwbvh_with<T: Boundable + Sync>(
    prims: &[T],
    params: BvhBuildParams,
    split: bool,
) -> CwBvh {
    let leaves = prims
        .par_iter()
        .enumerate()
        .map(|(i, p)| leaf(p.aabb(), i as u32))
        .collect();
    build_cwbvh_from_leaves(leaves, params, split)
}

/// The leaf of primitive `index` with box `aabb`, as [`build_cwbvh_from_leaves`] takes it.
#[inline]
pub fn leaf(aabb: Aabb, index: u32) -> Bvh2Node {
    Bvh2Node::new(aabb, 1, index)
}

/// [`build_cwbvh_with`] from the primitives' leaves (`leaves[i]` is [`leaf`]`(box, i)`), which
/// become the PLOC builder's first level as they are: the caller makes them straight from its
/// primitives, with no list of boxes beside them (32 bytes a primitive less at the build's peak:
/// `docs/design/bvh.md`). The tree is the one obvhs's `PlocBuilder::build` makes from those boxes.
pub fn build_cwbvh_from_leaves(
    leaves: Vec<Bvh2Node>,
    params: BvhBuildParams,
    split: bool,
) -> CwBvh {
    if leaves.is_empty() {
        return CwBvh::default();
    }
    let mut bvh2 = ploc(leaves, &params);
    obvhs::bvh2::reinsertion::ReinsertionOptimizer::default().run(
        &mut bvh2,
        params.reinsertion_batch_ratio,
        None,
    );
    let max_leaf = params.max_prims_per_leaf.clamp(1, 3);
    let top = if split {
        frontier(&bvh2, max_leaf)
    } else {
        Vec::new()
    };
    if top.len() < 2 {
        return convert(&bvh2, max_leaf);
    }
    // Frontier nodes of at most `max_leaf` primitives become leaves of the root (as the
    // conversion's cost model makes them); the others are converted on the pool.
    let children: Vec<Child> = top
        .par_iter()
        .map(|&(node, count)| {
            let aabb = *bvh2.nodes[node].aabb();
            if count <= max_leaf {
                Child::Leaf(aabb, leaf_primitives(&bvh2, node))
            } else {
                Child::Inner(aabb, convert(&subtree(&bvh2, node), max_leaf))
            }
        })
        .collect();
    join(*bvh2.nodes[0].aabb(), children)
}

/// obvhs's PLOC build from leaves: what `PlocBuilder::build` runs after making the leaves from
/// boxes (the same search distance, sort and threshold, so the same tree).
fn ploc(leaves: Vec<Bvh2Node>, params: &BvhBuildParams) -> Bvh2 {
    let n = leaves.len();
    let total = leaves
        .par_iter()
        .fold(Aabb::empty, |a, l| a.union(l.aabb()))
        .reduce(Aabb::empty, |a, b| a.union(&b));
    let mut bvh2 = Bvh2::default();
    bvh2.reset_for_reuse(n, Some((0..n as u32).collect()));
    let mut builder = PlocBuilder::new();
    builder.current_nodes = leaves;
    let (sort, depth) = (params.sort_precision, params.search_depth_threshold);
    let b = &mut builder;
    match params.ploc_search_distance {
        PlocSearchDistance::Minimum => {
            b.build_ploc_from_leaves::<1, false>(&mut bvh2, total, sort, depth)
        }
        PlocSearchDistance::VeryLow => {
            b.build_ploc_from_leaves::<2, false>(&mut bvh2, total, sort, depth)
        }
        PlocSearchDistance::Low => {
            b.build_ploc_from_leaves::<6, false>(&mut bvh2, total, sort, depth)
        }
        PlocSearchDistance::Medium => {
            b.build_ploc_from_leaves::<14, false>(&mut bvh2, total, sort, depth)
        }
        PlocSearchDistance::High => {
            b.build_ploc_from_leaves::<24, false>(&mut bvh2, total, sort, depth)
        }
        PlocSearchDistance::VeryHigh => {
            b.build_ploc_from_leaves::<32, false>(&mut bvh2, total, sort, depth)
        }
    }
    bvh2
}

/// A child of the joined root.
enum Child {
    /// A leaf: its box and its primitives (at most 3).
    Leaf(Aabb, Vec<u32>),
    /// A subtree converted on its own.
    Inner(Aabb, CwBvh),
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

/// Up to [`SPLIT_WAYS`] BVH2 nodes that together hold every primitive, with their primitive
/// counts: the root, then repeatedly the node of the most primitives (while it has more than
/// `max_leaf`) replaced by its two children. Splitting by count rather than by box keeps the
/// parts' work even and isolates small nodes of large boxes (a ground quad beside a million-
/// triangle mesh) as leaves, which is where the one-piece conversion puts them too; splitting
/// by box made each of that quad's two triangles an inner node of the root and cost 10 % of
/// closest-hit speed on `snell bench`'s mesh.
fn frontier(bvh2: &Bvh2, max_leaf: u32) -> Vec<(usize, u32)> {
    let counts = top_counts(bvh2, 0, 0);
    let count = |i: usize| counts.iter().find(|c| c.0 == i).map_or(0, |c| c.1);
    let mut top = vec![(0usize, count(0))];
    while top.len() < SPLIT_WAYS {
        let (k, &(node, n)) = top
            .iter()
            .enumerate()
            .max_by_key(|(_, c)| c.1)
            .expect("the frontier is never empty");
        if n <= max_leaf || bvh2.nodes[node].is_leaf() {
            break;
        }
        let first = bvh2.nodes[node].first_index as usize;
        top[k] = (first, count(first));
        top.insert(k + 1, (first + 1, count(first + 1)));
    }
    top
}

/// How deep [`top_counts`] records counts: the frontier's seven splits never go deeper.
const COUNT_DEPTH: usize = SPLIT_WAYS;

/// The primitive counts of the nodes at most [`COUNT_DEPTH`] levels below `node`, which
/// itself is `depth` levels below the root (the first levels count on the pool).
fn top_counts(bvh2: &Bvh2, node: usize, depth: usize) -> Vec<(usize, u32)> {
    fn count(bvh2: &Bvh2, node: usize) -> u32 {
        let n = &bvh2.nodes[node];
        if n.is_leaf() {
            n.prim_count
        } else {
            let c = n.first_index as usize;
            count(bvh2, c) + count(bvh2, c + 1)
        }
    }
    let n = &bvh2.nodes[node];
    if n.is_leaf() || depth == COUNT_DEPTH {
        return vec![(node, count(bvh2, node))];
    }
    let c = n.first_index as usize;
    let (mut a, b) = if depth < 3 {
        rayon::join(
            || top_counts(bvh2, c, depth + 1),
            || top_counts(bvh2, c + 1, depth + 1),
        )
    } else {
        (
            top_counts(bvh2, c, depth + 1),
            top_counts(bvh2, c + 1, depth + 1),
        )
    };
    // The children's own counts come first in their lists.
    let total = a[0].1 + b[0].1;
    a.extend(b);
    a.insert(0, (node, total));
    a
}

/// The primitives (original indices) in the subtree under `node`.
fn leaf_primitives(bvh2: &Bvh2, node: usize) -> Vec<u32> {
    let mut out = Vec::new();
    let mut todo = vec![node];
    while let Some(i) = todo.pop() {
        let n = &bvh2.nodes[i];
        if n.is_leaf() {
            let a = n.first_index as usize;
            out.extend_from_slice(&bvh2.primitive_indices[a..a + n.prim_count as usize]);
        } else {
            todo.push(n.first_index as usize + 1);
            todo.push(n.first_index as usize);
        }
    }
    out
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

/// One CWBVH whose root has `children` (leaves, and the roots of converted subtrees);
/// `total` bounds them all.
fn join(total: Aabb, children: Vec<Child>) -> CwBvh {
    let k = children.len();
    debug_assert!(k <= SPLIT_WAYS);
    let boxes: Vec<Aabb> = children
        .iter()
        .map(|c| match c {
            Child::Leaf(b, _) | Child::Inner(b, _) => *b,
        })
        .collect();
    let slots = octant_slots(&total, &boxes);
    let mut order: Vec<usize> = (0..k).collect();
    order.sort_by_key(|&j| slots[j]);

    let mut root = CwBvhNode {
        p: total.min.into(),
        child_base_idx: 1,
        primitive_base_idx: 0,
        ..Default::default()
    };
    let (e, scale) = quantization(&total);
    root.e = e;
    let inner = children
        .iter()
        .filter(|c| matches!(c, Child::Inner(..)))
        .count();
    let total_nodes = 1 + children
        .iter()
        .map(|c| match c {
            Child::Inner(_, t) => t.nodes.len(),
            Child::Leaf(..) => 0,
        })
        .sum::<usize>();
    let mut nodes = Vec::with_capacity(total_nodes);
    nodes.push(root);
    nodes.resize(1 + inner, CwBvhNode::default());
    // The root's leaf primitives come first (offsets from primitive_base_idx 0), then each
    // subtree's; internal children are stored contiguously in slot order, each subtree's
    // nodes 1.. after all of them.
    let mut prims = Vec::new();
    for &j in &order {
        if let Child::Leaf(_, p) = &children[j] {
            let s = slots[j];
            debug_assert!((1..=3).contains(&p.len()) && prims.len() + p.len() <= 24);
            // Leaf: the count in unary in the high three bits, the offset in the low five.
            root.child_meta[s] = prims.len() as u8 | (((1u8 << p.len()) - 1) << 5);
            prims.extend_from_slice(p);
        }
    }
    let mut rank = 0;
    let mut base = 1 + inner;
    for &j in &order {
        let s = slots[j];
        let b = &boxes[j];
        let lo = ((Vec3::from(b.min) - root.p) / scale).floor();
        let hi = ((Vec3::from(b.max) - root.p) / scale).ceil();
        let q = |x: f32| x.clamp(0.0, 255.0) as u8;
        root.child_min_x[s] = q(lo.x);
        root.child_min_y[s] = q(lo.y);
        root.child_min_z[s] = q(lo.z);
        root.child_max_x[s] = q(hi.x);
        root.child_max_y[s] = q(hi.y);
        root.child_max_z[s] = q(hi.z);
        let Child::Inner(_, part) = &children[j] else {
            continue;
        };
        root.imask |= 1 << s;
        // Internal child: 001 in the high bits, 24 + slot in the low five.
        root.child_meta[s] = (24 + s as u8) | 0b0010_0000;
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
        rank += 1;
    }
    nodes[0] = root;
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

    /// The PLOC build from leaves makes obvhs's tree: the same nodes and primitive order as
    /// `PlocBuilder::build` from the same boxes, for each search distance.
    #[test]
    fn leaves_build_obvhs_tree() {
        let b = boxes(20_000);
        let params = BvhBuildParams::fast_build();
        for distance in [
            PlocSearchDistance::Minimum,
            PlocSearchDistance::Low,
            PlocSearchDistance::High,
        ] {
            let p = BvhBuildParams {
                ploc_search_distance: distance,
                ..params
            };
            let ours = ploc(
                b.iter()
                    .enumerate()
                    .map(|(i, a)| leaf(*a, i as u32))
                    .collect(),
                &p,
            );
            let theirs = PlocBuilder::new().build(
                distance,
                &b,
                (0..b.len() as u32).collect(),
                p.sort_precision,
                p.search_depth_threshold,
            );
            assert_eq!(ours.primitive_indices, theirs.primitive_indices);
            assert_eq!(ours.nodes.len(), theirs.nodes.len());
            for (x, y) in ours.nodes.iter().zip(&theirs.nodes) {
                assert_eq!(
                    (x.aabb(), x.prim_count, x.first_index),
                    (y.aabb(), y.prim_count, y.first_index)
                );
            }
        }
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
            if n >= 1000 {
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

    /// Surface-area cost of a tree relative to its root box: Σ child-box area over inner
    /// children plus Σ area × primitive count over leaves (the expected node and primitive
    /// tests of a random ray that enters the root).
    fn sah(t: &CwBvh) -> f64 {
        let root = t.total_aabb.half_area() as f64;
        let mut cost = 0.0;
        for n in &t.nodes {
            for c in 0..8 {
                if n.is_child_empty(c) {
                    continue;
                }
                let a = n.child_aabb(c).half_area() as f64 / root;
                cost += if n.is_leaf(c) {
                    0.3 * a * leaf_range(n, c).1 as f64
                } else {
                    a
                };
            }
        }
        cost
    }

    /// The split tree costs about what the one-piece conversion's does, also with a few
    /// primitives of large boxes beside many small ones (the bench mesh's ground quad), which
    /// a split by box area used to turn into inner nodes of the root (10 % slower rays).
    #[test]
    fn split_tree_costs_what_the_whole_conversion_costs() {
        let mut b = boxes(20_000);
        b.push(Aabb::new(
            Vec3A::new(-50.0, -1.0, -50.0),
            Vec3A::new(50.0, -0.9, 50.0),
        ));
        b.push(Aabb::new(
            Vec3A::new(-50.0, -1.0, -50.0),
            Vec3A::new(50.0, -0.95, 50.0),
        ));
        let params = crate::accel::default_build_params();
        let split = sah(&build_cwbvh_with(&b, params, true));
        let whole = sah(&build_cwbvh_with(&b, params, false));
        assert!(split <= whole * 1.05, "split {split:.3}, whole {whole:.3}");
    }

    fn leaf_range(n: &CwBvhNode, c: usize) -> (usize, usize) {
        let meta = n.child_meta[c];
        let offset = (meta & 0b1_1111) as usize;
        let count = (meta >> 5).count_ones() as usize;
        (n.primitive_base_idx as usize + offset, count)
    }
}
