"""What the camera detector found, drawn into the frame: image_viewer's pictures.

Plain OpenCV and numpy on BGR images (and on the fields of a raw
sensor_msgs/Image), so that the drawing is tested without a running node.
"""
import cv2
import numpy as np

from token_detector.raspicam_detector import colour_blobs, colour_mask

BLOB_BGR = (0, 255, 255)        # yellow: everything the red mask keeps
DETECTION_BGR = (0, 255, 0)     # green: a detection's floor point, drawn back into the image
LABEL_BGR = (255, 255, 255)     # white: its distance and bearing
# Raw encodings a Gazebo camera may send, with the conversion to BGR.
RAW_TO_BGR = {"bgr8": None, "rgb8": cv2.COLOR_RGB2BGR, "mono8": cv2.COLOR_GRAY2BGR}


def bgr_of_raw(msg):
    """BGR image of a raw sensor_msgs/Image, or None for an unsupported or short one."""
    if msg.encoding not in RAW_TO_BGR:
        return None
    channels = 1 if msg.encoding == "mono8" else 3
    data = np.frombuffer(bytes(msg.data), dtype=np.uint8)
    if msg.step < msg.width * channels or len(data) < msg.step * msg.height:
        return None
    # Rows may be padded beyond width * channels: keep what step says is a row.
    rows = data[:msg.step * msg.height].reshape(msg.height, msg.step)
    image = rows[:, :msg.width * channels].reshape(msg.height, msg.width, channels)
    conversion = RAW_TO_BGR[msg.encoding]
    return image.copy() if conversion is None else cv2.cvtColor(image, conversion)


def floor_to_pixel(projection, x, y):
    """Image pixel (u, v) of a floor point: the detector's homography run backwards."""
    u, v, w = np.linalg.solve(projection.homography, [x, y, 1.0])
    return int(round(u / w)), int(round(v / w))


def annotate(image, detector):
    """A copy of a BGR frame with the detector's blobs and detections drawn on it."""
    annotated = image.copy()
    blobs = colour_blobs(colour_mask(image, detector.ranges, detector.kernel_size), detector.min_area)
    cv2.drawContours(annotated, [blob.reshape(-1, 1, 2) for blob in blobs], -1, BLOB_BGR, 1)
    for detection in detector.detect(image):
        u, v = floor_to_pixel(detector.projection, detection.x, detection.y)
        cv2.drawMarker(annotated, (u, v), DETECTION_BGR, cv2.MARKER_CROSS, 12, 2)
        label = "%.2f m %+.0f deg" % (detection.distance, np.degrees(detection.angle))
        cv2.putText(annotated, label, (u + 8, v - 8), cv2.FONT_HERSHEY_SIMPLEX, 0.45,
                    LABEL_BGR, 1, cv2.LINE_AA)
    return annotated
