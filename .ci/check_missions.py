"""Read the missions the tests exported with the real clients' own loaders.

Every .plan file under target/tmp/missions goes through MAVSDK's importer
(MissionRaw.import_qgroundcontrol_mission, on a System given by a second MAVSDK instance
acting as the autopilot on loopback), every .waypoints file through pymavlink's mavwp
loader. Each file's camera waypoints, converted back to the local frame with pymap3d, must
lie within 5 cm of the plan's cameras, and their yaw within 0.01 degrees, in route order:
the expectations are the `.expect.json` files the tests wrote beside them (the plan's
camera positions and headings, the origin, the firmware). Prints one line per file and
"N passed, N failed" at the end; exits 1 on any failure.
"""

import glob
import json
import math
import os
import sys

import pymap3d
from mavsdk import ComponentType, Configuration, Mavsdk
from mavsdk.plugins.mission_raw import MissionRaw
from pymavlink import mavwp

PORT = 14561


def connected_system():
    """A System to import with: a ground station talking to a MAVSDK autopilot on loopback."""
    autopilot = Mavsdk(Configuration.create_with_component_type(ComponentType.AUTOPILOT))
    autopilot.add_any_connection(f"udpout://127.0.0.1:{PORT}")
    autopilot.server_component()
    ground = Mavsdk(Configuration.create_with_component_type(ComponentType.GROUND_STATION))
    ground.add_any_connection(f"udpin://127.0.0.1:{PORT}")
    system = ground.first_autopilot(10.0)
    if system is None:
        sys.exit("MAVSDK: no autopilot appeared on loopback within 10 s")
    return (autopilot, ground), system


def shots(items, firmware):
    """(lat, lon, relative alt, yaw) of each camera waypoint: PX4's waypoint before its
    IMAGE_START_CAPTURE (yaw in param 4), ArduPilot's before its CONDITION_YAW (yaw in its
    param 1)."""
    out = []
    for k, (command, p, lat, lon, alt) in enumerate(items):
        if firmware == "px4" and command == 2000:
            c, q, la, lo, al = items[k - 1]
            assert c == 16, f"item {k - 1} is {c}, not a waypoint"
            out.append((la, lo, al, q[3]))
        if firmware == "ardupilot" and command == 115:
            c, q, la, lo, al = items[k - 1]
            assert c == 16, f"item {k - 1} is {c}, not a waypoint"
            out.append((la, lo, al, p[0]))
    return out


def check(path, items, home_alt, expect):
    origin = expect["origin"]
    found = shots(items, expect["firmware"])
    cameras = expect["cameras"]
    assert len(found) == len(cameras), f"{len(found)} shots for {len(cameras)} cameras"
    worst_m, worst_deg = 0.0, 0.0
    for (lat, lon, alt, yaw), cam in zip(found, cameras):
        e, n, u = pymap3d.geodetic2enu(
            lat, lon, home_alt + alt, origin["lat_deg"], origin["lon_deg"], origin["alt_m"]
        )
        x, y, z = cam["position"]
        d = math.dist((e, n, u), (x, y, z))
        want = (90.0 - cam["heading_deg"]) % 360.0
        off = abs((yaw - want + 540.0) % 360.0 - 180.0)
        assert d < 0.05, f"{cam['id']}: {d:.3f} m from the plan's camera"
        assert off < 0.01, f"{cam['id']}: yaw {yaw} against {want}"
        worst_m, worst_deg = max(worst_m, d), max(worst_deg, off)
    return f"{len(found)} cameras, within {worst_m * 100:.2f} cm and {worst_deg:.4f} deg"


def main():
    files = sorted(glob.glob("target/tmp/missions/*.plan") + glob.glob("target/tmp/missions/*.waypoints"))
    if not files:
        sys.exit("no missions found under target/tmp/missions")
    keep, system = connected_system()
    raw = MissionRaw(system)
    passed = failed = 0
    for path in files:
        expect = json.load(open(os.path.splitext(path)[0] + ".expect.json"))
        try:
            if path.endswith(".plan"):
                data = raw.import_qgroundcontrol_mission(os.path.abspath(path))
                items = [
                    (i.command, [i.param1, i.param2, i.param3, i.param4], i.x / 1e7, i.y / 1e7, i.z)
                    for i in data.mission_items
                ]
                home_alt = json.load(open(path))["mission"]["plannedHomePosition"][2]
            else:
                loader = mavwp.MAVWPLoader()
                loader.load(path)
                rows = [loader.wp(k) for k in range(loader.count())]
                home_alt = rows[0].z
                items = [
                    (w.command, [w.param1, w.param2, w.param3, w.param4], w.x, w.y, w.z)
                    for w in rows[1:]
                ]
            print(f"ok {path}: {check(path, items, home_alt, expect)}")
            passed += 1
        except AssertionError as e:
            print(f"FAILED {path}: {e}")
            failed += 1
    print(f"missions: {passed} passed, {failed} failed")
    del keep
    sys.exit(1 if failed else 0)


if __name__ == "__main__":
    main()
