"""Marker capture: detection in images, multi-camera tracking of marker objects, rig
calibration from ChArUco views. Images are numpy uint8 arrays, or bytes-like buffers
with their width and height when numpy is absent."""

from ._args import index_in, name_in, path_in, strings_in
from ._arrays import doubles_in, from_c_array, nest, numpy, read_structs
from ._defs import callback, make_def
from ._handle import Handle
from ._lib import MACROS, ffi, lib, struct_dict, text
from ._record import Record
from .demo import Demo
from .errors import Status, argument_error

PIXEL_FORMATS = {"gray": MACROS["DP_PIXEL_GRAY8"], "bgr": MACROS["DP_PIXEL_BGR8"],
                 "rgb": MACROS["DP_PIXEL_RGB8"]}
_CHANNELS = {"gray": 1, "bgr": 3, "rgb": 3}
CORNER_REFINEMENTS = {n: MACROS["DP_CORNERS_" + n.upper()] for n in
                      ("edges", "none", "subpix", "contour", "apriltag")}
DETECTORS = {n: MACROS["DP_DETECTOR_" + n.upper()] for n in ("auto", "opencv", "apriltag")}


class Marker(Record):
    """One detected marker: ``corners`` (4, 2) px clockwise from its top-left; ``pose``
    camera_T_marker when a camera file and marker side were given (``has_pose``)."""

    __slots__ = ("id", "refined", "corners", "has_pose", "pose", "rms_px", "alternative_rms_px")


class ObjectPose(Record):
    """A tracked object in one frame (dp_object_pose) and the frame's time ``t``."""

    __slots__ = ("t", "found", "cameras", "markers", "corners", "rejected_markers", "ambiguous",
                 "pose", "rms_px", "confidence", "sigma_position_m", "sigma_rotation_rad")


class CameraCalibration(Record):
    """One camera of a calibrated rig (dp_camera_calibration); ``camera_matrix`` (3, 3)."""

    __slots__ = ("width", "height", "views", "corners", "camera_matrix", "distortion",
                 "intrinsic_rms_px", "rig_rms_px", "world_T_camera")


def _refinement(options):
    """options with the names of "refinement" and "detector" replaced by their codes."""
    for key, names in (("refinement", CORNER_REFINEMENTS), ("detector", DETECTORS)):
        value = options.get(key)
        if isinstance(value, str):
            if value.lower() not in names:
                raise argument_error("%s: unknown %r; expected one of %s"
                                     % (key, value, ", ".join(names)), Status.ERR_UNKNOWN_NAME)
            options[key] = names[value.lower()]
    return options


def image_in(image, fmt=None, width=None, height=None):
    """(dp_image *, buffers to keep) of a numpy uint8 array (h, w) gray or (h, w, 3)
    BGR (fmt "rgb" for RGB), or of a bytes-like buffer with width, height and fmt."""
    np = numpy()
    if np is not None and isinstance(image, np.ndarray):
        if image.dtype != np.uint8 or image.ndim not in (2, 3) or \
                (image.ndim == 3 and image.shape[2] != 3):
            raise argument_error("image: expected uint8 (h, w) or (h, w, 3), got %s %s"
                                 % (image.dtype, image.shape))
        fmt = fmt or ("gray" if image.ndim == 2 else "bgr")
        if _CHANNELS.get(fmt) != (1 if image.ndim == 2 else 3):
            raise argument_error("format %r does not match an image of shape %s"
                                 % (fmt, image.shape))
        image = np.ascontiguousarray(image)
        height, width = image.shape[:2]
    else:
        fmt = fmt or "gray"
        if width is None or height is None:
            raise argument_error("image: a buffer needs width and height")
    if fmt not in PIXEL_FORMATS:
        raise argument_error("format: unknown %r; expected gray, bgr or rgb" % (fmt,),
                             Status.ERR_UNKNOWN_NAME)
    try:
        data = ffi.from_buffer("uint8_t[]", image)
    except TypeError:
        raise argument_error("image: expected a numpy array or a bytes-like object, got %s"
                             % type(image).__name__)
    stride = width * _CHANNELS[fmt]
    if len(data) < stride * height:
        raise argument_error("image: %d bytes for %d x %d %s" % (len(data), width, height, fmt))
    img = ffi.new("dp_image *")
    img.data, img.width, img.height, img.stride = data, width, height, stride
    img.format = PIXEL_FORMATS[fmt]
    return img, (data, image)


def _marker(m):
    corners = nest(list(m.corners), (4, 2))
    np = numpy()
    return Marker(id=m.id, refined=bool(m.refined),
                  corners=np.array(corners) if np is not None else corners,
                  has_pose=bool(m.has_pose), pose=from_c_array(m.pose), rms_px=m.rms_px,
                  alternative_rms_px=m.alternative_rms_px)


def detect_markers(image, *, format=None, width=None, height=None, **options):
    """Markers in an image: a file path (str or PathLike) or pixels (see :func:`image_in`).

    Every dp_detect_def field is a keyword: dictionary (a name such as "DICT_6X6_250" or
    a dictionary file), refinement ("edges", "none", "subpix", "contour", "apriltag"),
    detector ("auto": the AprilTag library for AprilTag families, "opencv", "apriltag"),
    camera_file, marker_side (m; with camera_file each marker gets a pose).
    Returns a list of :class:`Marker`.
    """
    keep = []
    d = make_def("dp_detect_def", _refinement(options), keep)
    if isinstance(image, str) or hasattr(image, "__fspath__"):
        return read_structs(lib.dp_detect_markers_file, path_in(image, "image"), "dp_marker",
                            _marker, d)
    img, buffers = image_in(image, format, width, height)
    return read_structs(lib.dp_detect_markers, img, "dp_marker", _marker, d)


class Tracker(Handle):
    """Cameras and marker objects -> object poses per frame. One thread at a time.

    Push every camera's image of a frame (:meth:`push_frame` / :meth:`push_file`), the
    frame closes when a later one starts or at :meth:`flush`; then read
    :meth:`object_pose` or make a :meth:`demo`.
    """

    _destroy = lib.dp_tracker_destroy
    _factories = "Tracker.create() or capture()"

    @classmethod
    def create(cls, camera_files, objects_file, world_T_cameras=None, **options):
        """A tracker for cameras (OpenCV calibration files) at ``world_T_cameras``
        ((n, 7); None: every camera at the origin) and the marker objects file.
        Every dp_tracker_def field is a keyword: refinement, tracking (bool),
        sync_tolerance_s, huber_px, outlier_marker_px."""
        keep = []
        d = make_def("dp_tracker_def", _refinement(options), keep)
        files, n = strings_in(camera_files, "camera_files", keep)
        poses = doubles_in(world_T_cameras, (n, 7), "world_T_cameras")
        out = ffi.new("dp_tracker **")
        lib.dp_tracker_create(files, poses.ptr, n, path_in(objects_file, "objects_file"), d, out)
        return cls._adopt(out[0])

    def __repr__(self):
        if self.closed:
            return "<demoplan.Tracker (closed)>"
        return "<demoplan.Tracker %d cameras, objects %s, %d frames>" % (
            self.camera_count, self.object_names, self.frame_count)

    def push_frame(self, camera, t, image, *, format=None, width=None, height=None):
        """Pushes camera ``camera``'s image taken at ``t`` (s); the image is not kept."""
        img, buffers = image_in(image, format, width, height)
        lib.dp_tracker_push_frame(self._handle, camera, t, img)

    def push_file(self, camera, t, path):
        """As :meth:`push_frame`, reading an image file."""
        lib.dp_tracker_push_file(self._handle, camera, t, path_in(path))

    def flush(self):
        """Closes the open frame, so that its poses can be read."""
        lib.dp_tracker_flush(self._handle)

    @property
    def camera_count(self):
        return int(lib.dp_tracker_camera_count(self._handle))

    @property
    def frame_count(self):
        """Closed frames."""
        return int(lib.dp_tracker_frame_count(self._handle))

    @property
    def object_names(self):
        h = self._handle
        return [text(lib.dp_tracker_object_name(h, i))
                for i in range(lib.dp_tracker_object_count(h))]

    def _object(self, obj):
        names = self.object_names
        if isinstance(obj, str):
            if obj not in names:
                raise argument_error("object: unknown %r; objects: %s" % (obj, ", ".join(names)),
                                     Status.ERR_UNKNOWN_NAME)
            return names.index(obj)
        return index_in(obj, len(names), "objects")

    def object_pose(self, frame, obj):
        """Object ``obj`` (index or name) in closed frame ``frame`` as an :class:`ObjectPose`."""
        t, p = ffi.new("double *"), ffi.new("dp_object_pose *")
        lib.dp_tracker_object_pose(self._handle, index_in(frame, self.frame_count, "frames"),
                                   self._object(obj), t, p)
        values = struct_dict(p[0])
        values.update(found=bool(values["found"]), ambiguous=bool(values["ambiguous"]),
                      pose=from_c_array(p.pose))
        return ObjectPose(t=t[0], **values)

    def object_poses(self, obj):
        """Object ``obj`` in every closed frame, a list of :class:`ObjectPose`."""
        return [self.object_pose(f, obj) for f in range(self.frame_count)]

    def sightings(self, camera, obj):
        """Closed frames in which ``camera`` saw at least one marker of ``obj``."""
        frames = ffi.new("size_t *")
        lib.dp_tracker_sightings(self._handle, camera, self._object(obj), frames)
        return int(frames[0])

    def demo(self, moving, fixed, smoothing_sigma_s=0.0):
        """The demonstration fixed_T_moving over the frames where both objects (names)
        were found, optionally Gaussian-smoothed."""
        out = ffi.new("dp_demo **")
        lib.dp_tracker_demo(self._handle, name_in(moving, "moving"), name_in(fixed, "fixed"),
                            smoothing_sigma_s, out)
        return Demo._adopt(out[0])


def capture(rig_file, objects_file, *, progress=None, should_stop=None, **options):
    """Runs a whole recording (a rig file: cameras, poses, image folders or videos)
    through a new :class:`Tracker` and returns it. ``progress(frames_done,
    frames_total)`` and ``should_stop()`` are optional callables; options are the
    dp_tracker_def fields as for :meth:`Tracker.create`."""
    keep = []
    d = make_def("dp_tracker_def", _refinement(options), keep)
    p = ffi.NULL if progress is None else callback("dp_frame_progress_fn", progress, "progress")
    s = ffi.NULL if should_stop is None else callback("dp_should_stop_fn", should_stop,
                                                      "should_stop")
    out = ffi.new("dp_tracker **")
    lib.dp_capture(path_in(rig_file, "rig_file"), path_in(objects_file, "objects_file"), d, p, s,
                   ffi.NULL, out)
    return Tracker._adopt(out[0])


def calibrate_rig(image_folders, output_dir=None, *, progress=None, **options):
    """Calibrates the cameras of a rig from their folders of ChArUco board views; writes
    camera<i>.yml and rig.json into ``output_dir`` when given. Every dp_calibration_def
    field is a keyword: squares_x, squares_y, square_m, marker_m, dictionary,
    min_corners. Returns one :class:`CameraCalibration` per camera."""
    if isinstance(image_folders, (str, bytes)) or hasattr(image_folders, "__fspath__"):
        image_folders = [image_folders]
    keep = []
    d = make_def("dp_calibration_def", options, keep)
    folders, n = strings_in(image_folders, "image_folders", keep)
    p = ffi.NULL if progress is None else callback("dp_frame_progress_fn", progress, "progress")
    out = ffi.new("dp_camera_calibration[]", max(n, 1))
    lib.dp_calibrate_rig(folders, n, d, path_in(output_dir, "output_dir"), p, ffi.NULL, out)
    result = []
    for i in range(n):
        values = struct_dict(out[i])
        matrix = nest(values["camera_matrix"], (3, 3))
        np = numpy()
        values.update(camera_matrix=np.array(matrix) if np is not None else matrix,
                      distortion=from_c_array(out[i].distortion),
                      world_T_camera=from_c_array(out[i].world_T_camera))
        result.append(CameraCalibration(**values))
    return result
