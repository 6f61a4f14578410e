#!/usr/bin/python3
"""Checks the launch files and the RViz configuration without a master (rosunit).

explore_robot.launch names drivers that are not installed here (they come from .rosinstall on the
robot), so roslaunch_add_file_check cannot resolve it. Here each variant (lidar x slam) is checked
the same way roslaunch-check does (XML, args, includes, substitutions, parameter files, packages and
executables of every node, package.xml dependencies), with throw-away stand-ins for the driver
packages that are missing, and the resolved graph is inspected: which nodes run, their parameters
and remaps. The stand-ins are made only for packages that rospack cannot find.
"""
import os
import shutil
import sys
import tempfile
import unittest

import yaml

HERE = os.path.dirname(os.path.abspath(__file__))
PKG = os.path.dirname(HERE)
LAUNCH = os.path.join(PKG, 'launch')
CONFIG = os.path.join(PKG, 'config')
# Driver package -> executables its nodes use (kobuki_node is a nodelet library, loaded by name).
DRIVERS = {'rplidar_ros': ['rplidarNode'], 'urg_node': ['urg_node'], 'hls_lfcd_lds_driver': ['hlds_laser_publisher']}
LIDARS = {'rplidar': ('rplidar_ros', 'serial_port', 'lidar_rplidar.yaml'),
          'hokuyo': ('urg_node', 'serial_port', 'lidar_hokuyo.yaml'),
          'lds': ('hls_lfcd_lds_driver', 'port', 'lidar_lds.yaml')}
STACK_NODES = ('/frontiers', '/planner', '/controller', '/explorer', '/results_plotter')


def _stub_missing_drivers():
    """Puts minimal packages for the missing drivers on ROS_PACKAGE_PATH; returns their folder."""
    import rospkg
    rospack = rospkg.RosPack()
    root = tempfile.mkdtemp(prefix='explorer_bringup_stubs_')
    for pkg, executables in DRIVERS.items():
        try:
            rospack.get_path(pkg)
            continue
        except rospkg.ResourceNotFound:
            pass
        os.makedirs(os.path.join(root, pkg))
        with open(os.path.join(root, pkg, 'package.xml'), 'w') as f:
            f.write('<?xml version="1.0"?>\n<package format="2"><name>%s</name><version>0.0.0</version>'
                    '<description>stand-in</description><maintainer email="a@b.c">x</maintainer>'
                    '<license>BSD</license><buildtool_depend>catkin</buildtool_depend></package>\n' % pkg)
        for exe in executables:
            path = os.path.join(root, pkg, exe)
            with open(path, 'w') as f:
                f.write('#!/bin/sh\nexit 1\n')
            os.chmod(path, 0o755)
    os.environ['ROS_PACKAGE_PATH'] = root + os.pathsep + os.environ.get('ROS_PACKAGE_PATH', '')
    return root


def _load(launch_file, args):
    """The resolved roslaunch config of launch_file with 'name:=value' args (roslaunch reads them
    from sys.argv, as roslaunch-check does)."""
    import roslaunch.config
    saved = sys.argv
    sys.argv = ['check_launch_files'] + list(args)
    try:
        return roslaunch.config.load_config_default([launch_file], 11311, verbose=False)
    finally:
        sys.argv = saved


def _check(launch_file, args):
    """roslaunch-check's verdict on launch_file with args: None when fine, else the errors."""
    import roslaunch.rlutil
    saved = sys.argv
    sys.argv = ['check_launch_files'] + list(args)
    try:
        return roslaunch.rlutil.check_roslaunch(launch_file)
    finally:
        sys.argv = saved


def _nodes(config):
    return {(n.namespace.rstrip('/') + '/' + n.name): n for n in config.nodes}


def _remaps(node):
    return dict(node.remap_args)


def _config_keys():
    """Every top-level key of config/*.yaml, with the files that hold it."""
    keys = {}
    for name in sorted(os.listdir(CONFIG)):
        if name.endswith('.yaml'):
            with open(os.path.join(CONFIG, name)) as f:
                for key in (yaml.safe_load(f) or {}):
                    keys.setdefault(key, []).append(name)
    return keys


def _launch_files():
    """The launch files of explorer_bringup/launch (recursively) and of every package's launch/."""
    found = []
    for top in [LAUNCH] + [os.path.join(os.path.dirname(PKG), p, 'launch') for p in sorted(os.listdir(os.path.dirname(PKG)))
                           if p != os.path.basename(PKG)]:
        for folder, _, files in os.walk(top):
            found += [os.path.join(folder, f) for f in sorted(files) if f.endswith('.launch')]
    return found


def _is_number(text):
    try:
        float(text)
        return True
    except (TypeError, ValueError):
        return False


def numeric_overrides(launch_file, config_keys):
    """Numbers written into a launch file over a key of config/*.yaml: a <param> whose value is a
    numeric literal (not an $(arg ...) a user passes per run), or an inline <rosparam> holding one.
    config/*.yaml is the single source of the numbers the stack runs with (issue #12)."""
    import xml.etree.ElementTree as ET
    found = []
    for el in ET.parse(launch_file).getroot().iter():
        if el.tag == 'param' and el.get('value') is not None:
            value, key = el.get('value').strip(), el.get('name', '').split('/')[-1]
            if '$(' not in value and _is_number(value) and key in config_keys:
                found.append('%s: <param name="%s" value="%s"/> overrides %s of %s' % (
                    os.path.relpath(launch_file, os.path.dirname(PKG)), el.get('name'), value, key,
                    ', '.join(config_keys[key])))
        elif el.tag == 'rosparam' and el.get('file') is None and (el.text or '').strip() and '$(' not in el.text:
            try:
                data = yaml.safe_load(el.text)
            except yaml.YAMLError:
                continue
            if not isinstance(data, dict):
                data = {el.get('param', '').split('/')[-1]: data}
            for key, value in data.items():
                if isinstance(value, (int, float)) and not isinstance(value, bool) and key in config_keys:
                    found.append('%s: <rosparam> sets %s: %s over %s' % (
                        os.path.relpath(launch_file, os.path.dirname(PKG)), key, value, ', '.join(config_keys[key])))
    return found


def _top_level_args(launch_file):
    import xml.etree.ElementTree as ET
    root = ET.parse(launch_file).getroot()
    # An <arg value=...> is computed inside the file, not one a user can set.
    return {a.get('name') for a in root.findall('arg') if a.get('value') is None}


class LaunchFiles(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.stubs = _stub_missing_drivers()
        with open(os.path.join(CONFIG, 'turtlebot2_kobuki.yaml')) as f:
            cls.profile = yaml.safe_load(f)

    @classmethod
    def tearDownClass(cls):
        shutil.rmtree(cls.stubs, ignore_errors=True)

    def test_robot_launch_every_lidar_and_slam_mode(self):
        f = os.path.join(LAUNCH, 'explore_robot.launch')
        for lidar, (pkg, port_key, cfg) in LIDARS.items():
            for slam in ('false', 'true'):
                args = ['lidar:=' + lidar, 'slam:=' + slam]
                with self.subTest(args=args):
                    self.assertIsNone(_check(f, args))
                    config = _load(f, args)
                    nodes = _nodes(config)
                    params = {k: p.value for k, p in config.params.items()}
                    self.assertIs(params['/use_sim_time'], False)
                    self.assertEqual(nodes['/lidar'].package, pkg)
                    self.assertEqual(params['/lidar/frame_id'], 'laser')
                    with open(os.path.join(CONFIG, cfg)) as fh:
                        self.assertEqual(params['/lidar/' + port_key], yaml.safe_load(fh)[port_key])
                    self.assertEqual(_remaps(nodes['/lidar']).get('scan'), '/scan')
                    base = nodes['/mobile_base']
                    self.assertEqual(base.package, 'nodelet')
                    self.assertEqual(base.args.split(), ['load', 'kobuki_node/KobukiNodelet', 'manager'])
                    self.assertEqual(_remaps(base).get('mobile_base/commands/velocity'), '/cmd_vel')
                    self.assertEqual(_remaps(base).get('mobile_base/odom'), 'odom')
                    self.assertIs(params['/mobile_base/publish_tf'], True)
                    self.assertEqual(params['/mobile_base/odom_frame'], self.profile['odom_frame'])
                    self.assertEqual(params['/mobile_base/base_frame'], self.profile['base_frame'])
                    self.assertIn('/robot_state_publisher', nodes)
                    self.assertIn('/manager', nodes)
                    for n in STACK_NODES:
                        self.assertIn(n, nodes)
                        if nodes[n].package == 'nodelet':
                            self.assertEqual(nodes[n].args.split()[-1], 'manager', n)
                    self.assertEqual('/mapping' in nodes, slam == 'false')
                    self.assertNotIn('/rviz', nodes)

    def test_robot_launch_ports_and_options(self):
        f = os.path.join(LAUNCH, 'explore_robot.launch')
        for lidar, (_, port_key, _) in LIDARS.items():
            with self.subTest(lidar=lidar):
                config = _load(f, ['lidar:=' + lidar, 'lidar_port:=/dev/ttyUSB7', 'lidar_frame:=base_scan',
                                   'kobuki_port:=/dev/ttyUSB3', 'rviz:=true', 'max_time:=60',
                                   'results_dir:=/tmp/r', 'strategy:=nearest'])
                params = {k: p.value for k, p in config.params.items()}
                self.assertEqual(params['/lidar/' + port_key], '/dev/ttyUSB7')
                self.assertEqual(params['/lidar/frame_id'], 'base_scan')
                self.assertEqual(params['/mobile_base/device_port'], '/dev/ttyUSB3')
                self.assertEqual(params['/explorer/max_time'], 60)
                self.assertEqual(params['/explorer/results_dir'], '/tmp/r')
                self.assertEqual(params['/frontiers/strategy'], 'nearest')
                self.assertIn('/rviz', _nodes(config))

    def test_robot_launch_refuses_an_unknown_lidar(self):
        import roslaunch.core
        with self.assertRaises(roslaunch.core.RLException) as ctx:
            _load(os.path.join(LAUNCH, 'explore_robot.launch'), ['lidar:=velodyne'])
        self.assertIn('lidar_velodyne.launch', str(ctx.exception))

    def test_robot_launch_has_the_sim_launch_args_that_apply(self):
        sim = _top_level_args(os.path.join(LAUNCH, 'explore_sim.launch'))
        robot = _top_level_args(os.path.join(LAUNCH, 'explore_robot.launch'))
        sim_only = {'world', 'x', 'y', 'yaw', 'speed', 'odom_noise'}  # odom_noise: the simulator's odometry error
        self.assertEqual(sim - sim_only - robot, set())
        for a in ('lidar', 'slam', 'rviz', 'strategy', 'results_dir', 'max_time'):
            self.assertIn(a, robot)

    def test_playback_launch(self):
        f = os.path.join(LAUNCH, 'playback.launch')
        args = ['bag:=/tmp/some.bag', 'rate:=2', 'start:=5', 'scan_topic:=/base_scan', 'base_frame:=base_link',
                'map_to_odom:=false', 'rviz:=true', 'urdf:=true']
        self.assertIsNone(_check(f, args))
        config = _load(f, args)
        nodes = _nodes(config)
        params = {k: p.value for k, p in config.params.items()}
        self.assertIs(params['/use_sim_time'], True)
        play = nodes['/player'].args.split()
        self.assertEqual(nodes['/player'].type, 'play')
        for expected in ('--clock', '/tmp/some.bag', '/base_scan:=/scan', '/odom:=/odom'):
            self.assertIn(expected, play)
        # Positional arguments before --topics (it takes every word after it); no /map from the bag.
        topics = play[play.index('--topics') + 1:]
        self.assertEqual(topics, ['/base_scan', '/odom', '/tf', '/tf_static'])
        self.assertEqual(play[play.index('--rate') + 1], '2')
        self.assertEqual(play[play.index('--start') + 1], '5')
        self.assertEqual(params['/mapping/base_frame'], 'base_link')
        self.assertEqual(params['/frontiers/base_frame'], 'base_link')
        self.assertIs(params['/mapping/publish_map_to_odom'], False)
        for n in ('/manager', '/mapping', '/frontiers', '/rviz', '/robot_state_publisher'):
            self.assertIn(n, nodes)
        for n in ('/planner', '/controller', '/explorer'):
            self.assertNotIn(n, nodes)
        # Defaults: our frames and identity map -> odom, no URDF, no RViz.
        config = _load(f, ['bag:=/tmp/some.bag'])
        params = {k: p.value for k, p in config.params.items()}
        self.assertEqual(params['/mapping/base_frame'], self.profile['base_frame'])
        self.assertIs(params['/mapping/publish_map_to_odom'], True)
        self.assertNotIn('/robot_description', params)
        self.assertNotIn('/rviz', _nodes(config))

    def test_record_launch(self):
        f = os.path.join(LAUNCH, 'record.launch')
        self.assertIsNone(_check(f, []))
        for prefix, flag in (('true', '--output-prefix=/tmp/run'), ('false', '--output-name=/tmp/run')):
            config = _load(f, ['output:=/tmp/run', 'prefix:=' + prefix, 'extra_topics:=/a /b'])
            rec = _nodes(config)['/recorder']
            self.assertEqual((rec.package, rec.type), ('rosbag', 'record'))
            words = rec.args.split()
            self.assertIn(flag, words)
            for topic in ('/scan', '/odom', '/tf', '/tf_static', '/map', '/explorer/status', '/explorer/done',
                          '/frontiers/frontiers', '/a', '/b'):
                self.assertIn(topic, words)

    def test_record_sim_helper(self):
        self.assertIsNone(_check(os.path.join(HERE, 'record_sim.launch'), ['output:=/tmp/x.bag']))

    def test_launch_files_set_no_numbers_over_the_config(self):
        keys = _config_keys()
        files = _launch_files()
        self.assertIn(os.path.join(LAUNCH, 'include', 'stack.launch'), files)
        found = [line for f in files for line in numeric_overrides(f, keys)]
        self.assertEqual(found, [], 'numbers belong in config/*.yaml:\n' + '\n'.join(found))

    def test_numeric_override_check_reports_literals_only(self):
        keys = {'max_iterations': ['planner.yaml'], 'seed': ['planner.yaml'], 'speed_factor': ['sim.yaml']}
        d = tempfile.mkdtemp(prefix='explorer_launch_check_')
        try:
            f = os.path.join(d, 'x.launch')
            with open(f, 'w') as fh:
                fh.write('<launch><arg name="seed" default="1"/><node pkg="a" type="b" name="n">'
                         '<param name="max_iterations" value="5000"/>'  # reported
                         '<param name="seed" value="$(arg seed)"/>'  # a per-run argument: fine
                         '<param name="num_worker_threads" value="6"/>'  # no config key: fine
                         '<rosparam>speed_factor: 2.0</rosparam>'  # reported
                         '</node></launch>')
            found = numeric_overrides(f, keys)
        finally:
            shutil.rmtree(d, ignore_errors=True)
        self.assertEqual(len(found), 2, found)
        self.assertIn('max_iterations', found[0])
        self.assertIn('speed_factor', found[1])

    def test_rviz_config_shows_every_part(self):
        with open(os.path.join(PKG, 'rviz', 'explorer.rviz')) as f:
            cfg = yaml.safe_load(f)
        displays = cfg['Visualization Manager']['Displays']
        shown = {(d['Class'], d.get('Topic') or d.get('Marker Topic')) for d in displays if d.get('Enabled', True)}
        # Topics as the nodelets publish them (docs/*.md) under the node names of stack.launch.
        for want in (('rviz/Map', '/map'), ('rviz/LaserScan', '/scan'), ('rviz/RobotModel', None),
                     ('rviz/MarkerArray', '/frontiers/markers'),  # cells, viewpoints, the chosen goal
                     ('rviz/MarkerArray', '/planner/tree'), ('rviz/Path', '/planner/path'),
                     ('rviz/MarkerArray', '/controller/markers')):  # lookahead point, checked arc
            self.assertIn(want, shown)
        self.assertEqual(cfg['Visualization Manager']['Global Options']['Fixed Frame'], 'map')


if __name__ == '__main__':
    import rosunit
    rosunit.unitrun('explorer_bringup', 'launch_files', LaunchFiles)
