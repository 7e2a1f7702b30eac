"""The closed-loop controllers as a JSBSim system file (docs/method.md#controllers).

One channel per loop of `msda.flight.loops.LOOPS`, each a JSBSim ``pid`` followed by an
optional ``lead_lag_filter`` ``(c1 s + c2)/(c3 s + c4)``, every gain a property so one loaded
model is re-flown with new gains without reloading. ``error = setpoint - measured`` (the
loop's `Loop.measured` property); a loop's output goes to the effectors its route
properties select (`msda.aircraft.properties.route`): radians of surface deflection for the
elevator, aileron and rudder, a throttle fraction for differential thrust (each
`Effector.autopilot_input`). Signs of the plant are absorbed in the gains (a loop whose
effector pushes the measured value down gets negative gains).

The lead-lag filter is bypassed while ``ap/<loop>/ll-on`` is 0 (the paper's "all zero means
unused"). The integrator freezes while the loop's effector is saturated (anti-windup through
the pid's trigger), and ``ap/<loop>/relay-on`` replaces the loop's output with
``ap/<loop>/relay-out``, which the relay tuning experiment (`msda.tuning.relay`) drives.
"""

from __future__ import annotations

from pathlib import Path
from xml.sax.saxutils import escape

from msda.aircraft.properties import effector_command, loop_property, route
from msda.flight.gains import GAIN_NAMES, LEAD_LAG_NAMES, UNITY_FILTER
from msda.flight.loops import EFFECTORS, LOOPS, Loop

#: The system file's name; the aircraft file includes it (`msda.aircraft.jsbsim_model`).
SYSTEM_NAME = "msda_autopilot"


def _loop_channel(row: Loop) -> list[str]:
    loop = row.name

    def p(name: str) -> str:
        return loop_property(loop, name)

    return [
        f'  <channel name="{loop}">',
        f'    <summer name="{p("error")}">',
        f"      <input>{p('setpoint')}</input>",
        f"      <input>-{row.measured}</input>",
        "    </summer>",
        f'    <pid name="{p("pid")}">',
        f"      <input>{p('error')}</input>",
        f"      <kp>{p('kp')}</kp>",
        f'      <ki type="trap">{p("ki")}</ki>',
        f"      <kd>{p('kd')}</kd>",
        f"      <trigger>{p('saturated')}</trigger>",
        "    </pid>",
        f'    <lead_lag_filter name="{p("lead-lag")}">',
        f"      <input>{p('pid')}</input>",
        *(f"      <{c}>{p(c)}</{c}>" for c in LEAD_LAG_NAMES),
        "    </lead_lag_filter>",
        f'    <switch name="{p("out")}">',
        f'      <default value="{p("pid")}"/>',
        f'      <test value="{p("relay-out")}">{p("relay-on")} == 1</test>',
        f'      <test value="{p("lead-lag")}">{p("ll-on")} == 1</test>',
        "    </switch>",
        # the integrator freezes while the routed effector is at its authority limit; the pid
        # reads last frame's flag, a declared property, since it is built before this test
        f'    <fcs_function name="{p("saturation-test")}">',
        "      <function><gt><abs><property>" + p("out") + "</property></abs>",
        f"        <property>{p('authority')}</property></gt></function>",
        f"      <output>{p('saturated')}</output>",
        "    </fcs_function>",
        "  </channel>",
    ]


def _authority(loop: str, authority: dict[str, float]) -> list[str]:
    terms = "".join(
        f"<product><property>{route(loop, e.name)}</property>"
        f"<value>{authority[e.name]!r}</value></product>"
        for e in EFFECTORS
    )
    # an unrouted loop has zero authority: keep its integrator frozen rather than winding up
    return [
        f'    <fcs_function name="{loop_property(loop, "authority")}">',
        f"      <function><sum>{terms}</sum></function>",
        "    </fcs_function>",
    ]


def _effector_sum(effector: str, output: str) -> list[str]:
    terms = "".join(
        f"<product><property>{route(row.name, effector)}</property>"
        f"<property>{loop_property(row.name, 'out')}</property></product>"
        for row in LOOPS
    )
    return [
        f'    <fcs_function name="{effector_command(effector)}">',
        f"      <function><sum>{terms}</sum></function>",
        f"      <output>{output}</output>",
        "    </fcs_function>",
    ]


#: Every loop property the system file declares, with its value after a reset: no gains,
#: the unity filter (bypassed), relay and lead-lag off.
_DECLARED = {
    **{name: 0.0 for name in GAIN_NAMES},
    **UNITY_FILTER,
    "setpoint": 0.0,
    "ll-on": 0.0,
    "relay-on": 0.0,
    "relay-out": 0.0,
    "saturated": 0.0,
}


def autopilot_xml(authority: dict[str, float]) -> str:
    """The system file's text.

    Parameters
    ----------
    authority : dict
        Each effector's authority (`msda.flight.loops.authorities`): maximum deflection
        (rad) of each surface, 1.0 (the throttle range) for differential thrust.
    """
    declared = []
    for row in LOOPS:
        declared += [
            f'  <property value="{v!r}">{loop_property(row.name, k)}</property>'
            for k, v in _DECLARED.items()
        ]
        declared += [
            f'  <property value="0.0">{route(row.name, e.name)}</property>' for e in EFFECTORS
        ]
    lines = [
        '<?xml version="1.0"?>',
        f'<system name="{SYSTEM_NAME}">',
        "  <!-- " + escape("msda closed-loop controllers; see msda.flight.autopilot") + " -->",
        *declared,
        '  <channel name="authority">',
    ]
    for row in LOOPS:
        lines += _authority(row.name, authority)
    lines.append("  </channel>")
    for row in LOOPS:
        lines += _loop_channel(row)
    lines.append('  <channel name="routing">')
    for effector in EFFECTORS:
        lines += _effector_sum(effector.name, effector.autopilot_input)
    lines += ["  </channel>", "</system>", ""]
    return "\n".join(lines)


def write_autopilot(systems_dir: str | Path, authority: dict[str, float]) -> Path:
    """Write ``<systems_dir>/msda_autopilot.xml``; the aircraft file includes it by name."""
    path = Path(systems_dir) / f"{SYSTEM_NAME}.xml"
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(autopilot_xml(authority))
    return path
