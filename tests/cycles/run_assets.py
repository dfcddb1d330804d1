"""glint against Blender's Cycles on real glTF assets (tools/compare_cycles.py): the Khronos samples
Debian ships in assimp-testmodels, where installed, and assets made with Blender's principled
material and exported by Blender itself (tools/make_cycles_assets.py). Each must stay at or below
its mean FLIP limit. Skipped (77) without Blender."""
import os
import shutil
import subprocess
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
SAMPLES = Path("/usr/share/assimp/models/glTF2")
# (file, FLIP limit): about 1.25 times the mean FLIP measured at these settings (docs/cycles.md says
# why each differs: mostly Cycles' principled v1, whose Disney diffuse and undimmed base are not
# glTF's Lambertian base under a coating, and glTF features glint does not read yet).
ASSETS = [
    (SAMPLES / "BoxTextured-glTF/BoxTextured.gltf", 0.07),
    (SAMPLES / "BoxTextured-glTF-Binary/BoxTextured.glb", 0.07),
    (SAMPLES / "BoxTextured-glTF-Embedded/BoxTextured.gltf", 0.07),
    (SAMPLES / "glTF-Sample-Models/AnimatedMorphCube-glTF/AnimatedMorphCube.gltf", 0.05),
    (SAMPLES / "cameras/Cameras.gltf", 0.04),
    (SAMPLES / "textureTransform/TextureTransformTest.gltf", 0.055),
    (SAMPLES / "ClearCoat-glTF/ClearCoatTest.gltf", 0.08),
    (SAMPLES / "2CylinderEngine-glTF-Binary/2CylinderEngine.glb", 0.13),
    (SAMPLES / "BoxTexcoords-glTF/boxTexcoords.gltf", 0.155),
    (SAMPLES / "BoxTextured-glTF-pbrSpecularGlossiness/BoxTextured.gltf", 0.11),
    (SAMPLES / "BoxBadNormals-glTF-Binary/BoxBadNormals.glb", 0.175),
    ("sphere_grid.glb", 0.15),
    ("dielectrics.glb", 0.145),
    ("emitters.glb", 0.13),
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
                                   "--flip", str(limit), "--resolution", "240x180", "--spp", "256",
                                   "--cycles-spp", "256"],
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
