"""Team mates in the Raspberry Pi camera: their markers, and where their bodies stand.

The LDS-01 scans over another Burger, and a robot that has not localized yet
cannot place the poses its team mates share (they are in the map frame): two
localizing robots meet blind (measured on the lab world: two of them pressed on
each other in a dead end for two minutes). As the seed suggests, every team
robot wears a marker the others' cameras see: a sleeve round its upper plates of
a saturated colour that is not token red.

The camera looks down (about 22 degrees on the Burger), so a near marker's
top leaves the image, but its lower rim shows out to about 1.3 m. The middle
of the blob's lowest row is the rim's point nearest the camera. The floor
point that pixel shows (the token detector's GroundProjection) lies on the
same ray, beyond the marker: the ray is at the rim's height after (camera
height - rim height) / camera height of its way to the floor, and the body
centre is one marker radius farther on, in the same direction.
"""
import numpy as np

from token_detector.raspicam_detector import MORPHOLOGY_KERNEL, colour_blobs, colour_mask

# Every saturated hue but the token's red (raspicam_detector.RED_RANGES ends at 15 and starts at 165).
MARKER_RANGES = (((20, 120, 60), (160, 255, 255)),)
MIN_AREA = 40.0     # px^2: the simulator's marker 1.3 m ahead still covers 215 px^2


class MateSighting(object):
    """Body centres (x, y in base_footprint) of the team mates whose markers a camera frame shows.

    projection: the camera's token_detector GroundProjection; camera_position: (x, y, z) of the
    camera in base_footprint (m); marker_bottom, marker_radius: the sleeve's lower rim height and
    radius (m); max_distance: farther sightings are left out (m).
    """

    def __init__(self, projection, camera_position, marker_bottom, marker_radius, max_distance=1.0,
                 ranges=MARKER_RANGES, min_area=MIN_AREA, kernel_size=MORPHOLOGY_KERNEL):
        self.projection = projection
        self.camera_xy = np.asarray(camera_position[:2], dtype=float)
        self.camera_z = float(camera_position[2])
        if not 0.0 <= marker_bottom < self.camera_z:
            raise ValueError("the marker's rim (%.3f m) must be below the camera (%.3f m)"
                             % (marker_bottom, self.camera_z))
        self.rim_share = (self.camera_z - float(marker_bottom)) / self.camera_z
        self.marker_radius = float(marker_radius)
        self.max_distance = float(max_distance)
        self.ranges, self.min_area, self.kernel_size = ranges, float(min_area), int(kernel_size)

    def centres(self, image):
        """[(x, y)] of the bodies whose markers the BGR image shows, nearest first."""
        found = []
        for blob in colour_blobs(colour_mask(image, self.ranges, self.kernel_size), self.min_area):
            bottom = blob[blob[:, 1] == blob[:, 1].max()]
            floor = self.projection.to_ground((bottom[:, 0].mean(), bottom[0, 1]))[0]
            if np.isnan(floor).any():
                continue
            ray = floor - self.camera_xy
            length = float(np.hypot(*ray))
            centre = self.camera_xy + ray * (self.rim_share + self.marker_radius / length)
            if np.hypot(*centre) <= self.max_distance:
                found.append((float(centre[0]), float(centre[1])))
        return sorted(found, key=lambda point: np.hypot(*point))
