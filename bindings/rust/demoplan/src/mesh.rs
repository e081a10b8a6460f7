//! Triangle meshes: loaded with assimp (in an isolated helper process) or from arrays.

use std::path::Path;

use demoplan_sys as sys;

use crate::error::{check, invalid, Result};
use crate::ffi::{c_path, def_traits, handle, init_def, out_handle, read_items};

/// How COLLADA's up axis is handled (`DP_UP_AXIS_*`).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum UpAxis {
    /// Keep the coordinates as stored (the default).
    Keep,
    /// Rotate the file's up axis onto +Z as its tag says.
    Convert,
}

/// Options of [`Mesh::load`] (`dp_mesh_load_def`), from `dp_mesh_load_def_init`.
#[derive(Clone)]
pub struct MeshLoadDef {
    raw: sys::dp_mesh_load_def,
}

def_traits!(MeshLoadDef);

impl MeshLoadDef {
    /// The defaults: scale 1, `UpAxis::Keep`, no time limit.
    pub fn new() -> MeshLoadDef {
        let raw = init_def(sys::dp_mesh_load_def_init);
        MeshLoadDef { raw }
    }

    /// Factor applied to every vertex (e.g. 0.001 for a file in millimetres).
    pub fn scale(mut self, scale: f64) -> MeshLoadDef {
        self.raw.scale = scale;
        self
    }

    /// COLLADA up-axis handling.
    pub fn up_axis(mut self, up: UpAxis) -> MeshLoadDef {
        self.raw.up_axis = match up {
            UpAxis::Keep => sys::DP_UP_AXIS_KEEP,
            UpAxis::Convert => sys::DP_UP_AXIS_CONVERT,
        };
        self
    }

    /// Wall-clock limit of the load (s).
    pub fn time_limit_s(mut self, seconds: f64) -> MeshLoadDef {
        self.raw.time_limit_s = seconds;
        self
    }
}

handle!(
    /// A triangle mesh (`dp_mesh`). Immutable; scenes keep their own reference, so it
    /// may be dropped after it was added to one.
    Mesh,
    sys::dp_mesh,
    sys::dp_mesh_destroy
);

// SAFETY: a dp_mesh is immutable and documented as shareable across threads.
unsafe impl Send for Mesh {}
unsafe impl Sync for Mesh {}

impl Mesh {
    /// Loads STL, OBJ, PLY, COLLADA or glTF 2 (by extension), all meshes merged.
    pub fn load(path: impl AsRef<Path>, def: &MeshLoadDef) -> Result<Mesh> {
        let p = c_path(path.as_ref())?;
        // SAFETY: p is NUL-terminated; def was filled by its init function.
        out_handle(|out| unsafe { sys::dp_mesh_load(p.as_ptr(), &def.raw, out) })
            .map(Mesh::from_raw)
    }

    /// A mesh from vertices (m) and zero-based triangle indices (copied).
    pub fn from_arrays(vertices: &[[f64; 3]], triangles: &[[u32; 3]]) -> Result<Mesh> {
        // SAFETY: [T; 3] arrays are 3 contiguous values; both are copied.
        out_handle(|out| unsafe {
            sys::dp_mesh_from_arrays(
                vertices.as_ptr() as *const f64,
                vertices.len(),
                triangles.as_ptr() as *const u32,
                triangles.len(),
                out,
            )
        })
        .map(Mesh::from_raw)
    }

    /// An axis-aligned box of the given full sizes (m), centred on the origin: 12 triangles.
    pub fn cuboid(size: [f64; 3]) -> Result<Mesh> {
        if size.iter().any(|s| !(*s > 0.0)) {
            return Err(invalid(format!("box sizes {:?} must be > 0", size)));
        }
        let [hx, hy, hz] = [size[0] / 2.0, size[1] / 2.0, size[2] / 2.0];
        let mut v = Vec::with_capacity(8);
        for i in 0..8 {
            let pick = |bit: usize, h: f64| if i & bit != 0 { h } else { -h };
            v.push([pick(1, hx), pick(2, hy), pick(4, hz)]);
        }
        // Two outward-facing triangles per face (vertex index bits: x=1, y=2, z=4).
        #[rustfmt::skip]
        let t = [
            [0, 2, 3], [0, 3, 1], [4, 5, 7], [4, 7, 6], [0, 1, 5], [0, 5, 4],
            [2, 6, 7], [2, 7, 3], [0, 4, 6], [0, 6, 2], [1, 3, 7], [1, 7, 5],
        ];
        Mesh::from_arrays(&v, &t)
    }

    /// Number of triangles.
    pub fn triangle_count(&self) -> usize {
        // SAFETY: a live handle.
        unsafe { sys::dp_mesh_triangle_count(self.raw()) }
    }

    /// Number of vertices.
    pub fn vertex_count(&self) -> usize {
        // SAFETY: a live handle.
        unsafe { sys::dp_mesh_vertex_count(self.raw()) }
    }

    /// Line and point primitives dropped at load.
    pub fn dropped_primitives(&self) -> usize {
        // SAFETY: a live handle.
        unsafe { sys::dp_mesh_dropped_primitives(self.raw()) }
    }

    /// Axis-aligned bounding box (min, max) of the vertices (m).
    pub fn bounds(&self) -> Result<([f64; 3], [f64; 3])> {
        let (mut lo, mut hi) = ([0.0; 3], [0.0; 3]);
        // SAFETY: both arrays have 3 doubles.
        check(unsafe { sys::dp_mesh_bounds(self.raw(), lo.as_mut_ptr(), hi.as_mut_ptr()) })?;
        Ok((lo, hi))
    }

    /// The vertices (m).
    pub fn vertices(&self) -> Result<Vec<[f64; 3]>> {
        // SAFETY: the buffer holds `cap` vertices of 3 doubles.
        read_items([0.0; 3], |buf, cap, n| unsafe {
            sys::dp_mesh_vertices(self.raw(), buf as *mut f64, cap, n)
        })
    }

    /// The triangles as zero-based vertex indices.
    pub fn triangles(&self) -> Result<Vec<[u32; 3]>> {
        // SAFETY: the buffer holds `cap` triangles of 3 indices.
        read_items([0u32; 3], |buf, cap, n| unsafe {
            sys::dp_mesh_triangles(self.raw(), buf as *mut u32, cap, n)
        })
    }
}
