"""glint against Blender's Cycles on real glTF assets (tools/compare_cycles.py): the Khronos samples
Debian ships in assimp-testmodels, where installed, and assets made with Blender's principled
material and exported by Blender itself (tools/make_cycles_assets.py). Each must reach mean FLIP
<= its limit (0.05 unless a reason below says otherwise). Skipped (77) without Blender."""
import os
import shutil
import subprocess
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
SAMPLES = Path("/usr/share/assimp/models/glTF2")
ASSETS = [  # (file, FLIP limit)
    (SAMPLES / "BoxTextured-glTF/BoxTextured.gltf", 0.05),
    (SAMPLES / "BoxTextured-glTF-Binary/BoxTextured.glb", 0.05),
    (SAMPLES / "BoxTextured-glTF-Embedded/BoxTextured.gltf", 0.05),
    (SAMPLES / "BoxTexcoords-glTF/boxTexcoords.gltf", 0.05),
    (SAMPLES / "2CylinderEngine-glTF-Binary/2CylinderEngine.glb", 0.05),
    ("sphere_grid.glb", 0.05),
    ("dielectrics.glb", 0.05),
]


def main():
    blender = shutil.which("blender")
    if not blender:
        print("blender is not installed: skipped")
        return 77
    failed = []
    with tempfile.TemporaryDirectory(prefix="glint-cycles-assets-") as work:
        env = {k: v for k, v in os.environ.items() if not k.startswith("PYTHON")}
        env["PATH"] = str(Path(blender).resolve().parent) + os.pathsep + env.get("PATH", "")
        subprocess.run([blender, "-b", "--factory-startup", "-noaudio", "-P", str(ROOT / "tools" / "make_cycles_assets.py"),
                        "--", work], check=True, capture_output=True, env=env)
        for asset, limit in ASSETS:
            path = asset if Path(asset).is_absolute() else Path(work) / asset
            if not path.is_file():
                print(f"{asset}: not installed, skipped")
                continue
            done = subprocess.run([sys.executable, str(ROOT / "tools" / "compare_cycles.py"), str(path),
                                   "--flip", str(limit), "--spp", "64", "--cycles-spp", "128"],
                                  capture_output=True, text=True)
            print(done.stdout.strip() or done.stderr.strip())
            if done.returncode != 0:
                failed.append(f"{path.name} ({done.returncode})")
    if failed:
        print("failed: " + ", ".join(failed))
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
