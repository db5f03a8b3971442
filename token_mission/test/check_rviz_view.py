#!/usr/bin/env python3
"""Opens rviz with one config on a virtual screen and checks that the view shows something.

~config: the .rviz file. The launch file around it starts the nodes whose data
the view displays. The screenshot is saved to ~screenshot (PNG) for a person
to look at; the test asserts that rviz stays up and that its 3D view is not a
blank background: more than ~min_colours colours and a share of more than
~min_content of its pixels that differ from the most common one.

Optional, for views whose layers come and go with a running mission:
~display_colours: names of displays of the config whose `Color` must be seen
  in the view, ~colours: {name: [r, g, b]} further colours that must be seen
  (colours the nodes set, such as markers'); each in at least ~min_pixels
  pixels within ~tolerance per channel;
~check_topics: every enabled display's topic is published with the type the
  display shows;
~wait: wall s after the first screenshot during which the screenshot is taken
  again every ~poll s until every check passes (0: one screenshot). A colour
  counts once any screenshot of the window showed it: a tour's plan and goal
  come and go, and a short plan hides under the robot.
"""
import os
import shutil
import subprocess
import tempfile
import time
import unittest

import cv2
import rospy
import rostest

from token_mission.rviz_view import colour_count, content_share, read_displays, topic_problems
from token_mission.xwd import read_xwd

SCREEN = (1280, 900)
SETTLE = 15.0       # wall s for rviz to start and draw


def free_display():
    for number in range(90, 140):
        if not os.path.exists('/tmp/.X11-unix/X%d' % number) and not os.path.exists('/tmp/.X%d-lock' % number):
            return number
    raise RuntimeError('no free X display number')


class RvizView(unittest.TestCase):
    def setUp(self):
        self.config = rospy.get_param('~config')
        self.screenshot = rospy.get_param('~screenshot')
        self.min_colours = rospy.get_param('~min_colours', 50)
        self.min_content = rospy.get_param('~min_content', 0.01)
        self.display_colours = rospy.get_param('~display_colours', [])
        self.colours = rospy.get_param('~colours', {})
        self.min_pixels = rospy.get_param('~min_pixels', 20)
        self.tolerance = rospy.get_param('~tolerance', 12)
        self.check_topics = rospy.get_param('~check_topics', False)
        self.wait = rospy.get_param('~wait', 0.0)
        self.poll = rospy.get_param('~poll', 2.0)
        self.fbdir = tempfile.mkdtemp()
        display = free_display()
        self.xvfb = subprocess.Popen(['Xvfb', ':%d' % display, '-screen', '0', '%dx%dx24' % SCREEN,
                                      '-fbdir', self.fbdir, '-nolisten', 'tcp'])
        env = dict(os.environ, DISPLAY=':%d' % display, LIBGL_ALWAYS_SOFTWARE='1')
        time.sleep(1.0)
        self.rviz = subprocess.Popen(['rviz', '-d', self.config], env=env,
                                     stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)

    def tearDown(self):
        for process in (self.rviz, self.xvfb):
            process.terminate()
            process.wait(10)
        shutil.rmtree(self.fbdir)

    def wanted_colours(self, displays):
        """{what: (r, g, b)} of ~display_colours and ~colours."""
        by_name = dict((display.name, display) for display in displays)
        wanted = {}
        for name in self.display_colours:
            self.assertIn(name, by_name, '%s has no display named %r' % (self.config, name))
            display = by_name[name]
            self.assertTrue(display.enabled and display.colour, 'display %r is off or has no Color' % name)
            wanted['display %r' % name] = display.colour
        for name, colour in self.colours.items():
            wanted[name] = tuple(colour)
        return wanted

    def look(self, displays, wanted):
        """The screen (RGB), the failed checks of this frame and the colours it shows."""
        with open(os.path.join(self.fbdir, 'Xvfb_screen0'), 'rb') as dump:
            image = read_xwd(dump.read())
        # The 3D view sits right of the displays panel and below the tool bar.
        view = image[80:760, 380:1180]
        colours, content = content_share(view)
        counts = dict((name, colour_count(view, colour, self.tolerance)) for name, colour in wanted.items())
        rospy.loginfo('%s: %d colours, %.1f %% content, colour pixels %s', os.path.basename(self.config),
                      colours, 100 * content, counts)
        failures = []
        if colours <= self.min_colours:
            failures.append('the 3D view is blank (%d colours)' % colours)
        if content <= self.min_content:
            failures.append('the 3D view shows only its background (%.2f %% content)' % (100 * content))
        if self.check_topics:
            published = dict(rospy.get_published_topics())
            failures += topic_problems(displays, published)
        shown = set(name for name, count in counts.items() if count > self.min_pixels)
        return image, failures, shown

    def test_view_is_not_empty(self):
        self.assertTrue(os.path.isfile(self.config), '%s does not exist' % self.config)
        with open(self.config) as config:
            displays = read_displays(config.read())
        wanted = self.wanted_colours(displays)
        time.sleep(SETTLE)
        deadline = time.time() + self.wait
        seen, best, best_shown = set(), None, -1
        while True:
            self.assertIsNone(self.rviz.poll(), 'rviz exited with %s' % self.rviz.returncode)
            image, failures, shown = self.look(displays, wanted)
            if len(shown) > best_shown:
                best, best_shown = image, len(shown)
            seen |= shown
            unseen = sorted(set(wanted) - seen)
            if (not failures and not unseen) or time.time() >= deadline or rospy.is_shutdown():
                break
            time.sleep(self.poll)
        # The frame with the most layers on, for a person to look at.
        cv2.imwrite(self.screenshot, best[:, :, ::-1])
        rospy.loginfo('screenshot %s', self.screenshot)
        failures += ['%s %s: never more than %d pixels' % (name, wanted[name], self.min_pixels) for name in unseen]
        if failures:
            self.fail('%s (screenshot %s)' % ('; '.join(failures), self.screenshot))


if __name__ == '__main__':
    rospy.init_node('check_rviz_view')
    rostest.rosrun('token_mission', 'rviz_view', RvizView)
