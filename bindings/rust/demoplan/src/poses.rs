//! Poses and the library's pure pose helpers (thread-safe).

use demoplan_sys as sys;

use crate::error::{check, Result};

/// A pose: x, y, z (m), qw, qx, qy, qz (unit quaternion), as the C API passes them.
/// Input quaternions must have a norm within 1e-6 of 1.
pub type Pose = [f64; 7];

/// The identity pose.
pub const IDENTITY: Pose = [0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0];

/// Roll, pitch, yaw (rad; R = Rz(yaw) Ry(pitch) Rx(roll), as URDF) to a quaternion wxyz.
pub fn rpy_to_quat(rpy: [f64; 3]) -> Result<[f64; 4]> {
    let mut q = [0.0; 4];
    // SAFETY: both arrays have the sizes the C function reads and writes.
    check(unsafe { sys::dp_rpy_to_quat(rpy.as_ptr(), q.as_mut_ptr()) })?;
    Ok(q)
}

/// A unit quaternion wxyz to roll, pitch, yaw (rad).
pub fn quat_to_rpy(quat_wxyz: [f64; 4]) -> Result<[f64; 3]> {
    let mut rpy = [0.0; 3];
    // SAFETY: as above.
    check(unsafe { sys::dp_quat_to_rpy(quat_wxyz.as_ptr(), rpy.as_mut_ptr()) })?;
    Ok(rpy)
}

/// A pose from a position (m) and roll, pitch, yaw (rad).
pub fn pose_from_xyz_rpy(xyz: [f64; 3], rpy: [f64; 3]) -> Result<Pose> {
    let q = rpy_to_quat(rpy)?;
    Ok([xyz[0], xyz[1], xyz[2], q[0], q[1], q[2], q[3]])
}

/// A pose as a row-major 4x4 homogeneous matrix.
pub fn pose_to_matrix(pose: &Pose) -> Result<[f64; 16]> {
    let mut m = [0.0; 16];
    // SAFETY: as above.
    check(unsafe { sys::dp_pose_to_matrix(pose.as_ptr(), m.as_mut_ptr()) })?;
    Ok(m)
}

/// A row-major 4x4 matrix (rotation block orthonormal, last row 0 0 0 1) as a pose.
pub fn matrix_to_pose(matrix: &[f64; 16]) -> Result<Pose> {
    let mut p = [0.0; 7];
    // SAFETY: as above.
    check(unsafe { sys::dp_matrix_to_pose(matrix.as_ptr(), p.as_mut_ptr()) })?;
    Ok(p)
}

/// `a * b`: b applied in a's frame.
pub fn compose(a: &Pose, b: &Pose) -> Result<Pose> {
    let mut out = [0.0; 7];
    // SAFETY: as above.
    check(unsafe { sys::dp_pose_compose(a.as_ptr(), b.as_ptr(), out.as_mut_ptr()) })?;
    Ok(out)
}

/// `a^-1`.
pub fn inverse(a: &Pose) -> Result<Pose> {
    let mut out = [0.0; 7];
    // SAFETY: as above.
    check(unsafe { sys::dp_pose_inverse(a.as_ptr(), out.as_mut_ptr()) })?;
    Ok(out)
}

/// `a^-1 * b`: b expressed in a's frame.
pub fn relative(a: &Pose, b: &Pose) -> Result<Pose> {
    let mut out = [0.0; 7];
    // SAFETY: as above.
    check(unsafe { sys::dp_pose_relative(a.as_ptr(), b.as_ptr(), out.as_mut_ptr()) })?;
    Ok(out)
}
