"""Every pinned upstream source names a version its repository really has.

../shared/upstream/refs.tsv lists each upstream repository's branches and tags with their
commits. A .rosinstall entry that names a branch which went away (turtlebot3's noetic-devel)
makes `wstool init` and tools/setup.sh fail on the first step.
"""
import csv
import os

import pytest
import yaml

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
UPSTREAM = os.environ.get('TOKEN_UPSTREAM', os.path.join(ROOT, '..', 'shared', 'upstream'))
REFS = os.path.join(UPSTREAM, 'refs.tsv')
ROSINSTALLS = ['.rosinstall', 'underlay.rosinstall']


def entries(name):
    with open(os.path.join(ROOT, name)) as stream:
        return [spec for entry in yaml.safe_load(stream) for kind, spec in entry.items()]


@pytest.fixture(scope='module')
def refs():
    if not os.path.isfile(REFS):
        if os.environ.get('CI'):
            pytest.fail('%s is missing: CI has shared/ beside the clone' % REFS)
        pytest.skip('no %s here (set TOKEN_UPSTREAM)' % REFS)
    known = {}
    with open(REFS) as stream:
        for row in csv.DictReader(stream, delimiter='\t'):
            known.setdefault(row['repository'], {})[row['ref']] = row['commit']
    return known


@pytest.mark.parametrize('rosinstall', ROSINSTALLS)
def test_every_version_exists_upstream(rosinstall, refs):
    for spec in entries(rosinstall):
        assert spec['uri'] in refs, '%s: %s is not a repository of refs.tsv' % (rosinstall, spec['uri'])
        repo = refs[spec['uri']]
        version = str(spec['version'])
        assert version in repo or version in repo.values(), (
            '%s: %s has no branch, tag or commit %s' % (rosinstall, spec['local-name'], version))


@pytest.mark.parametrize('rosinstall', ROSINSTALLS)
def test_versions_are_commits(rosinstall):
    # A branch moves under the user: what was tested is a commit.
    for spec in entries(rosinstall):
        version = str(spec['version'])
        assert len(version) == 40 and all(c in '0123456789abcdef' for c in version), (
            '%s: %s is pinned to %r, not a commit' % (rosinstall, spec['local-name'], version))


def test_the_robot_sources_are_there():
    names = [spec['local-name'] for spec in entries('.rosinstall')]
    assert sorted(names) == ['hls_lfcd_lds_driver', 'pixy_ros', 'raspicam_node']
