"""The Foxglove layout of the live view and of a recorded scene (docs/live.md).

The file is in the format the Foxglove app exports and imports ("Layouts" menu, "Import from
file"): ``configById`` (panel id ``<type>!<name>`` -> its configuration), ``layout`` (the
split tree of those ids), ``globalVariables``, ``userNodes``, ``playbackConfig``. The panel
configurations are written by the SDK's layout types (``foxglove.layouts``), which carry the
app's field names; their own ``Layout`` container is for the SDK's embedded viewers only, not
the app's import. The channels come from :data:`arc_tvc_sim.scene.CHANNELS`, so the layout
names what the live view and the scene file serve. The repository holds it as
:data:`LAYOUT_FILE` (``scripts/scene --layout`` writes it; a test keeps the two equal).
"""

from __future__ import annotations

import json

import foxglove.layouts as fl

from arc_tvc_core.validate import COMMAND_FRAME, STATE_FRAME
from arc_tvc_core.vehicle import WHEELS
from arc_tvc_ros import topics as tp
from arc_tvc_ros.topics import absolute
from arc_tvc_sim.scene import CAR, CHANNELS, COURSE, PREDICTION, TRANSFORMS

LAYOUT_FILE = 'docs/live-layout.json'
"""The layout in the repository, relative to its root."""


def _config(config, title: str) -> dict:
    """A panel's configuration as the app stores it (the SDK's field names, its title)."""
    return {**json.loads(config.to_json()), 'foxglovePanelTitle': title}


def _plot(title: str, *series: tuple[str, str]) -> dict:
    return _config(fl.PlotConfig(
        paths=[fl.PlotSeries(value=value, label=label, enabled=True,
                             timestamp_method='receiveTime') for value, label in series],
        show_legend=True, legend_display='top', is_synced=True, x_axis_val='timestamp'),
        title)


def _split(direction: str, items: list, percent: list[float] | None = None):
    """The app's split tree (binary) of ``items`` side by side, ``percent`` of each."""
    percent = percent or [100.0 / len(items)] * len(items)
    if len(items) == 1:
        return items[0]
    first = percent[0] / sum(percent) * 100.0
    return {'first': items[0], 'second': _split(direction, items[1:], percent[1:]),
            'direction': direction, 'splitPercentage': round(first, 3)}


def layout() -> dict:
    """The layout: 3D scene, plots, state table.

    A 3D panel following ``base_link`` with the scene channels; plots of the lateral error and
    sideslip, steer and camber (measured and commanded), the yaw moment demanded and
    achieved, and the four wheel torques; the allocator mode over time; a table of
    ``vehicle/state``. Plots are on the receive time, which is the stamp in the live view and
    the log time in a file.
    """
    vehicle, alloc, act = (CHANNELS[k] for k in ('vehicle', 'allocator', 'actuators'))
    three_d = _config(fl.ThreeDeeConfig(
        follow_tf=COMMAND_FRAME, fixed_frame=STATE_FRAME, follow_mode='follow-position',
        topics={CHANNELS[k]: fl.BaseRendererSceneUpdateTopicSettings(visible=True)
                for k in (CAR, PREDICTION, COURSE)},
        camera_state=fl.ThreeDeeCameraState(
            distance=35.0, perspective=True, phi=55.0, theta_offset=180.0,
            target_offset=(8.0, 0.0, 0.0), target=(0.0, 0.0, 0.0),
            target_orientation=(0.0, 0.0, 0.0, 1.0), fovy=45.0, near=0.5, far=5000.0)),
        'Car and course')
    panels = {
        '3D!scene': three_d,
        'Plot!tracking': _plot('Lateral error [m], sideslip [deg]',
                               (f'{vehicle}.e_y', 'e_y [m]'),
                               (f'{vehicle}.beta_deg', 'beta [deg]')),
        'Plot!steer_camber': _plot('Steer and camber [deg]',
                                   (f'{vehicle}.delta_f_deg', 'delta_f'),
                                   (f'{act}.delta_cmd_deg', 'delta_f command'),
                                   (f'{vehicle}.gamma_r_deg', 'gamma_r'),
                                   (f'{act}.gamma_cmd_deg', 'gamma_r command')),
        'Plot!yaw_moment': _plot('Yaw moment [N m]', (f'{alloc}.delta_mz', 'demanded'),
                                 (f'{alloc}.mz_achieved', 'achieved')),
        'Plot!torques': _plot('Wheel torques [N m]',
                              *((f'{alloc}.torque_{w}', w.upper()) for w in WHEELS)),
        'StateTransitions!mode': _config(fl.StateTransitionsConfig(
            paths=[fl.StateTransitionsSeries(value=f'{alloc}.mode', label='allocator mode',
                                             enabled=True, timestamp_method='receiveTime')],
            is_synced=True), 'Allocator mode'),
        'Table!state': _config(fl.TableConfig(topic_path=absolute(tp.STATE)), 'Vehicle state'),
    }
    left = _split('column', ['3D!scene', 'Table!state'], [75.0, 25.0])
    right = _split('column', ['Plot!tracking', 'Plot!steer_camber', 'Plot!yaw_moment',
                              'Plot!torques', 'StateTransitions!mode'])
    return {'configById': panels, 'globalVariables': {}, 'userNodes': {},
            'playbackConfig': {'speed': 1.0}, 'layout': _split('row', [left, right],
                                                               [60.0, 40.0])}


def layout_text() -> str:
    """The layout as the committed file holds it (indented JSON, a newline at the end)."""
    return json.dumps(layout(), indent=2) + '\n'


def layout_topics() -> set[str]:
    """The channels the app subscribes to with this layout.

    What its panels show, and the transforms the 3D panel follows (``/tf`` and the scene's
    ``FrameTransforms``).
    """
    data = layout()
    topics = {absolute(tp.TF), CHANNELS[TRANSFORMS]}
    for config in data['configById'].values():
        topics |= set(config.get('topics', {}))
        topics |= {p['value'].partition('.')[0] for p in config.get('paths', [])}
        if 'topicPath' in config:
            topics.add(config['topicPath'])
    return topics
