//! The patch hierarchy: one binary tree per planar group.
//!
//! A *group* is the patches of one object that lie in one plane (a wall, the table top,
//! one side of two table legs). Within a group every node shares the plane's normal, so a
//! node seen from far away is a flat area with a normal, and the unoccluded kernel between
//! two nodes is the same `cos cos / (π r²)` as between two patches. Nodes of different
//! orientations are never merged: a cluster of mixed normals would need a direction-
//! dependent area, and the rooms this tool lights have few enough planes (a box room has
//! six, a table about twenty) that linking group roots pairwise costs nothing.
//!
//! Nodes are split across the middle of the longest side of their bounding box (patches
//! go by their centroids), so a regular grid of patches gives sub-rectangles. Parents come
//! before their children in [`Tree::nodes`], which lets the solver pull radiosity up in
//! reverse order and push irradiance down in order.

// Per-node arrays are walked in step; index loops say that most plainly.
#![allow(clippy::needless_range_loop)]

use std::collections::BTreeMap;

use glam::DVec3;

use crate::radiosity::geometry::Geometry;

/// No child.
const NONE: u32 = u32::MAX;

/// One node: a set of coplanar patches of one object.
#[derive(Debug, Clone)]
pub struct Node {
    /// The node's patches are `Tree::order[start..end]`.
    pub start: u32,
    /// End of the range.
    pub end: u32,
    /// Children (both or neither).
    pub children: [u32; 2],
    /// Total area, m^2.
    pub area_m2: f64,
    /// Area-weighted centroid, m.
    pub centroid: DVec3,
    /// The group's unit normal.
    pub normal: DVec3,
    /// Largest distance from the centroid to a corner of its patches, m.
    pub radius_m: f64,
    /// Bounding box of its patches' corners.
    pub lo: DVec3,
    /// Upper corner of the bounding box.
    pub hi: DVec3,
    /// Which planar group it belongs to.
    pub group: u32,
    /// Quadrature points `Tree::points[points.0..points.1]`.
    pub points: (u32, u32),
}

impl Node {
    /// A single patch.
    pub fn is_leaf(&self) -> bool {
        self.children[0] == NONE
    }

    /// The eight corners of the bounding box.
    pub fn box_corners(&self) -> [DVec3; 8] {
        let (a, b) = (self.lo, self.hi);
        std::array::from_fn(|k| {
            DVec3::new(
                if k & 1 == 0 { a.x } else { b.x },
                if k & 2 == 0 { a.y } else { b.y },
                if k & 4 == 0 { a.z } else { b.z },
            )
        })
    }
}

/// Every group's tree, in one array.
#[derive(Debug, Clone)]
pub struct Tree {
    /// Nodes, parents before children.
    pub nodes: Vec<Node>,
    /// Patch indices in node order.
    pub order: Vec<u32>,
    /// The root of each group.
    pub roots: Vec<u32>,
    /// Per patch: its group.
    pub group_of: Vec<u32>,
    /// Per patch: its leaf node.
    pub leaf_of: Vec<u32>,
    /// Quadrature points (position, area weight) of all nodes.
    pub points: Vec<(DVec3, f64)>,
}

impl Tree {
    /// Group the patches by object and plane and build each group's tree.
    pub fn new(geom: &Geometry) -> Tree {
        let n = geom.len();
        let size = geom.scene_size_m.max(1e-300);
        // Planes are told apart at a relative 1e-9 of the scene, as the occluder test does.
        let q = |x: f64| (x / (1e-9 * size)).round() as i64;
        let mut groups: BTreeMap<(u32, [i64; 4]), Vec<u32>> = BTreeMap::new();
        for i in 0..n {
            let nrm = geom.normals[i];
            let d = nrm.dot(geom.polys[i][0]);
            let key = [q(nrm.x * size), q(nrm.y * size), q(nrm.z * size), q(d)];
            groups
                .entry((geom.objects[i], key))
                .or_default()
                .push(i as u32);
        }
        let mut t = Tree {
            nodes: Vec::with_capacity(2 * n),
            order: Vec::with_capacity(n),
            roots: Vec::with_capacity(groups.len()),
            group_of: vec![0; n],
            leaf_of: vec![0; n],
            points: Vec::new(),
        };
        for (g, (_, patches)) in groups.into_iter().enumerate() {
            for &p in &patches {
                t.group_of[p as usize] = g as u32;
            }
            let start = t.order.len() as u32;
            t.order.extend_from_slice(&patches);
            let root = t.push_node(geom, start, t.order.len() as u32, g as u32);
            t.roots.push(root);
            t.split_below(geom, root);
        }
        t.assign_points(geom);
        t
    }

    fn push_node(&mut self, geom: &Geometry, start: u32, end: u32, group: u32) -> u32 {
        let ids = &self.order[start as usize..end as usize];
        let mut area = 0.0;
        let mut weighted = DVec3::ZERO;
        let mut lo = DVec3::splat(f64::INFINITY);
        let mut hi = DVec3::splat(f64::NEG_INFINITY);
        for &i in ids {
            let i = i as usize;
            area += geom.areas_m2[i];
            weighted += geom.centroids[i] * geom.areas_m2[i];
            for v in &geom.polys[i] {
                lo = lo.min(*v);
                hi = hi.max(*v);
            }
        }
        let centroid = if area > 0.0 {
            weighted / area
        } else {
            geom.centroids[ids[0] as usize]
        };
        let radius_m = ids
            .iter()
            .flat_map(|&i| geom.polys[i as usize].iter())
            .map(|v| (*v - centroid).length())
            .fold(0.0, f64::max);
        self.nodes.push(Node {
            start,
            end,
            children: [NONE; 2],
            area_m2: area,
            centroid,
            normal: geom.normals[ids[0] as usize],
            radius_m,
            lo,
            hi,
            group,
            points: (0, 0),
        });
        (self.nodes.len() - 1) as u32
    }

    /// Split `root` and its descendants down to single patches, parents first.
    fn split_below(&mut self, geom: &Geometry, root: u32) {
        let mut queue = std::collections::VecDeque::from([root]);
        while let Some(k) = queue.pop_front() {
            let node = &self.nodes[k as usize];
            let (s, e, group) = (node.start as usize, node.end as usize, node.group);
            if e - s == 1 {
                self.leaf_of[self.order[s] as usize] = k;
                continue;
            }
            let ext = node.hi - node.lo;
            let axis = if ext.x >= ext.y && ext.x >= ext.z {
                0
            } else if ext.y >= ext.z {
                1
            } else {
                2
            };
            let key = |i: &u32| geom.centroids[*i as usize][axis];
            self.order[s..e].sort_by(|a, b| key(a).total_cmp(&key(b)).then(a.cmp(b)));
            // Cut at the middle of the box, so that the rows and columns of a surface's
            // grid stay whole and nodes are rectangles; the median where that cuts nothing
            // off.
            let half = 0.5 * (node.lo[axis] + node.hi[axis]);
            let cut = self.order[s..e].partition_point(|i| key(i) < half);
            let cut = if cut == 0 || cut == e - s {
                (e - s) / 2
            } else {
                cut
            };
            let mid = (s + cut) as u32;
            let a = self.push_node(geom, s as u32, mid, group);
            let b = self.push_node(geom, mid, e as u32, group);
            self.nodes[k as usize].children = [a, b];
            queue.push_back(a);
            queue.push_back(b);
        }
    }

    /// Four points per node that match its area, centroid and second moment of area: in
    /// the principal axes `e1, e2` of the moment, `c ± a e1 ± b e2` with `a² = λ1 / A`,
    /// `b² = λ2 / A` and a quarter of the area each. On a rectangle this is the 2×2
    /// Gauss–Legendre rule, exact to degree 3, so the node kernel's error falls as
    /// (size/distance)⁴ rather than the (size/distance)² of a centroid rule. Moments are
    /// gathered bottom-up by the parallel-axis theorem from each patch's own (its 2×2
    /// Gauss points integrate a bilinear quad's second moment exactly).
    fn assign_points(&mut self, geom: &Geometry) {
        let n = self.nodes.len();
        // In-plane second moments [uu, uv, vv] about each node's centroid.
        let mut moment = vec![[0.0f64; 3]; n];
        let basis = |normal: DVec3| {
            let u = normal.any_orthonormal_vector();
            (u, normal.cross(u))
        };
        for k in (0..n).rev() {
            let node = &self.nodes[k];
            let (u, v) = basis(node.normal);
            let c = node.centroid;
            let at = |p: DVec3, w: f64| {
                let d = p - c;
                let (x, y) = (d.dot(u), d.dot(v));
                [w * x * x, w * x * y, w * y * y]
            };
            let mut m = [0.0; 3];
            if node.is_leaf() {
                for &(p, w) in &geom.samples2[self.order[node.start as usize] as usize] {
                    let t = at(p, w);
                    (0..3).for_each(|i| m[i] += t[i]);
                }
            } else {
                for ch in node.children {
                    let child = &self.nodes[ch as usize];
                    // Parallel axes: the child's moment about its own centroid (same
                    // normal, so the same basis) plus its area at its offset.
                    let t = at(child.centroid, child.area_m2);
                    let cm = moment[ch as usize];
                    (0..3).for_each(|i| m[i] += t[i] + cm[i]);
                }
            }
            moment[k] = m;
        }
        for k in 0..n {
            let node = &self.nodes[k];
            let (u, v) = basis(node.normal);
            let [xx, xy, yy] = moment[k];
            // Eigen-decomposition of [[xx, xy], [xy, yy]].
            let half_tr = 0.5 * (xx + yy);
            let disc = (0.25 * (xx - yy) * (xx - yy) + xy * xy).sqrt();
            let (l1, l2) = (half_tr + disc, (half_tr - disc).max(0.0));
            let angle = 0.5 * (2.0 * xy).atan2(xx - yy);
            let e1 = u * angle.cos() + v * angle.sin();
            let e2 = node.normal.cross(e1);
            let area = node.area_m2.max(1e-300);
            let (a, b) = ((l1 / area).sqrt(), (l2 / area).sqrt());
            let start = self.points.len() as u32;
            for (sa, sb) in [(-1.0, -1.0), (1.0, -1.0), (1.0, 1.0), (-1.0, 1.0)] {
                self.points.push((
                    node.centroid + e1 * (sa * a) + e2 * (sb * b),
                    0.25 * node.area_m2,
                ));
            }
            self.nodes[k].points = (start, self.points.len() as u32);
        }
    }

    /// Quadrature points of node `k`.
    pub fn points_of(&self, k: u32) -> &[(DVec3, f64)] {
        let (a, b) = self.nodes[k as usize].points;
        &self.points[a as usize..b as usize]
    }

    /// The patch of a leaf.
    pub fn patch_of_leaf(&self, k: u32) -> usize {
        self.order[self.nodes[k as usize].start as usize] as usize
    }
}
