#!/usr/bin/env bash
# Rewrites docs/cli.md from a kinsim binary:
#   docs/make_cli_md.sh build/apps/kinsim/kinsim > docs/cli.md
# Every subcommand that `kinsim --help` lists (and the subcommands those list) gets a section
# `## kinsim NAME`: a paragraph below, then exactly what `kinsim NAME --help` prints, with the
# binary's path written as `kinsim`. tests/harness/cli_doc_test.cpp checks the file against the
# binary.
set -euo pipefail

if [ $# -ne 1 ]; then
  echo "usage: $0 KINSIM_BINARY > docs/cli.md" >&2
  exit 2
fi
bin=$1

# `kinsim ARGS --help` with the binary's path replaced by `kinsim`.
help_of() {
  local text
  text=$("$bin" "$@" --help)
  printf '%s\n' "${text//"$bin"/kinsim}"
}

# The names in the `Subcommands:` section of a help text (two-space indent, then the name).
subcommands_of() {
  awk '/^Subcommands:/ { on = 1; next } on && /^$/ { exit } on && /^  [A-Za-z0-9]/ { print $1 }'
}

describe() {
  case "$1" in
    render) cat <<'T' ;;
Renders a scene (a YAML file, see [scenes.md](scenes.md)) into organized clouds, depth, labels
and motion masks, in kinsim's layout or the TUM RGB-D one ([outputs](scenes.md#outputs---layout-kinsim-the-default)).
Without a scene, `render` uses the built-in default scene (a copy of `scenes/default.yaml`
compiled into the binary). Same scene and seed give byte-identical files for any `--threads`.
T
    convert) cat <<'T' ;;
Mesh to point cloud: the mesh's vertices with their texture colour, or `--sample N` points drawn
on its surface (seeded by `--seed`), written as PCD or PLY.
T
    bench) cat <<'T' ;;
Benchmarks, medians, with each ratio measured in the same run. The suite is the positional
argument, so the suites share these options: `render` renders the default scene (writers
excluded) and, in the same run, Embree's bare `rtcIntersect16` loop on the same committed scene;
`core` runs PCL and kinsim on the same organized cloud in one process; `motion` times motion
detection alone; `pipeline` the online moving-shape system's stages; `all` runs every suite and
writes `DIR/bench.json`, `report.html` and `report.md`. Figures: [benchmarks.md](benchmarks.md).
T
    demo) cat <<'T' ;;
Renders the default scene into `out/demo/` (files and pictures) and runs normals and motion
detection on it (`out/demo/normals/`, `motion_detected/`); `./build.sh demo` builds kinsim and
runs it.
T
    validate-noise) cat <<'T' ;;
Measures the Kinect noise model against the figures of the literature and a real frame; see
[noise-model.md](noise-model.md).
T
    validate-real) cat <<'T' ;;
Compares the simulated noise (`--noise MODEL` or `--noise-profile P`) with your own real Kinect
frames, each holding a large plane; see [noise-model.md](noise-model.md) for the figures against
real frames.
T
    noise) cat <<'T' ;;
Noise profiles fitted to real Kinect frames: `kinsim noise fit` fits a profile, which
`kinsim render --noise-profile` and `kinsim validate-real --noise-profile` then use; see
[noise-model.md](noise-model.md).
T
    "noise fit") cat <<'T' ;;
Fits the noise model's free parameters (`--model kinect` or `kinect-fast`) to real frames of one
device, each holding a large plane, and writes the profile as YAML.
T
    normals) cat <<'T' ;;
Surface normals and curvature of a PCD cloud: `--method exact` is PCA with PCL's own arithmetic
(as PCL NormalEstimation), `--method fast` integral-image window statistics (as
IntegralImageNormalEstimation). `kinsim normals` reads ascii, binary and binary_compressed PCD
files and writes `pcl::PointNormal` files byte-identical to `pcl::io::savePCDFileBinary`; see
[library.md](library.md#the-perception-core).
T
    describe) cat <<'T' ;;
PFH, FPFH, VFH or CVFH descriptors of a cloud with normals, as PCL 1.13's estimators compute
them; see [descriptors.md](descriptors.md).
T
    mesh) cat <<'T' ;;
Exports one instance of a seeded parametric generator; the same name and seed always give the
same mesh. `.glb`/`.gltf` are glTF 2.0, `.obj` carries colours as `v x y z r g b`, `.ply` is
binary with uchar colours; any of them can be placed in a scene with `mesh:`. The generators:
[scenes.md](scenes.md#objects-to-recognize-kinsim-mesh).
T
    dataset) cat <<'T' ;;
Renders a labeled dataset from a spec that lists models and how to look at them. Resumable
(rerunning the same command keeps every finished sample), sharded (`--shard I --num-shards N`,
then `--merge DIR`) and verified (`--verify DIR` re-hashes every file); `--browse DIR` writes
`DIR/index.html`, a static page of the samples' thumbnails with filters and each sample's
manifest entry; see [datasets.md](datasets.md).
T
    motion) cat <<'T' ;;
Reads two organized PCD files of a static sensor (e.g. `cloud/N.pcd` of `kinsim render`) and
writes `DIR/mask.png`, `DIR/regions.json`, `DIR/moving.pcd` and `DIR/preview.png`. Every
detector parameter is an option; see [library.md](library.md#motion-detection).
T
    validate-motion) cat <<'T' ;;
Runs motion detection on a rendered sequence (by default the default scene with its Kinect
noise, 30 frames) and scores it against the renderer's ground-truth motion mask: precision and
recall; `--pictures` writes each pair's detection against ground truth. See
[library.md](library.md#motion-detection).
T
    experiment) cat <<'T' ;;
Runs one experiment and writes `DIR/result.json` (`experiment`, `metrics`, `targets`, `met`),
`DIR/result.md` (tables, confusion matrices) and plots; it exits non-zero when a target is
missed. The default run of each is a representative subset, `--full` the whole protocol. See
[experiments.md](experiments.md).
T
    golden) cat <<'T' ;;
`golden/` holds checked-in results that every change is checked against; `check` recomputes
them and compares, `update` rewrites them. See [verification.md](verification.md#golden-results).
T
    "golden check") cat <<'T' ;;
Recomputes each case and prints one line per case: `ok`, or `FAILED` with the first differing
key and both values. Hashes of deterministic outputs must be equal; floating results within the
tolerance the file's section states.
T
    "golden update") cat <<'T' ;;
Computes every selected case before it writes any file, and writes each atomically; every file
records the command that remakes it. Review the diff afterwards.
T
    train) cat <<'T' ;;
Renders (or reuses) the spec's samples, describes each `split: train` object view with VFH,
trains an RBF SVM and a chi-square FLANN kd-tree (exact search), and writes the model as one
file, atomically. See [experiments.md](experiments.md#recognition-kinsim-train-classify-recognize).
T
    classify) cat <<'T' ;;
Classifies a segmented object cloud with a `kinsim train` model (`{"class", "confidence",
"points", "novelty", "svm_class"}`), or, given an organized frame, segments it and classifies
each cluster; `unknown` where the cloud lies farther from every training view than new
instances of the trained classes come (novelty > 1).
T
    recognize) cat <<'T' ;;
The nearest training views of a segmented object cloud: class, instance, pose and chi-square,
optionally re-ranked by the view's metric size and height profile (`--camera-pose`, `--rerank`,
`--extent-weight`), as in the retrieval experiment; with the model's novelty gate, `novelty`
and `unknown` as in classify.
T
    *) echo "The \`kinsim $1\` subcommand." ;;
  esac
}

section() {  # NAME... (e.g. `noise fit`)
  printf '## kinsim %s\n\n' "$*"
  describe "$*"
  printf '\n```\n'
  help_of "$@"
  printf '```\n\n'
}

cat <<'T'
# The `kinsim` command

This file is written by `docs/make_cli_md.sh build/apps/kinsim/kinsim > docs/cli.md`; the help
texts are the binary's own, and `tests/harness/cli_doc_test.cpp` checks that they match.

T
cat <<'T'
```
kinsim render [SCENE.yaml] --out DIR [--sensor kinect-vga|kinect-qvga] [--frames N] [--seed S]
              [--noise none|kinect|kinect-fast|kinect-white | --noise-profile P] [--threads N]
              [--layout kinsim|tum] [--viewpoint sensor|world] [--strategy instanced|flattened]
              [--no-preview]
kinsim convert MESH OUT.pcd|OUT.ply [--sample N] [--seed S]
kinsim normals IN.pcd OUT.pcd --radius R [--method exact|fast] [--threads N]
kinsim describe IN.pcd OUT.pcd --descriptor pfh|fpfh|vfh|cvfh [--radius R] [--indices FILE]
                [--vfh-mode pcl-compatible|corrected] [cvfh options, see --help] [--threads N]
kinsim mesh GENERATOR OUT.glb|.gltf|.obj|.ply [--seed S]
            (GENERATOR: chair|table|bookshelf|plane|corner|edge|cylinder|sphere|cone|torus|
             mug|bowl|box|can|bottle|ball|funnel|ring)
kinsim dataset SPEC.yaml --out DIR [--shard I --num-shards N] [--threads N]
kinsim dataset --merge DIR | --verify DIR | --browse DIR
kinsim bench render|core|motion|pipeline [--scene SCENE] [--sensor kinect-vga|kinect-qvga]
             [--threads N] [--frames N] [--json FILE]
kinsim bench core [--cloud FRAME.pcd] [--radii R,...] [--sections S,...] [--repeat N]
                  [--pcl-repeat N] [--plots DIR] [...]
kinsim bench all --out DIR [--quick] [...]
kinsim validate-noise [--out DIR] [--golden FILE] [--threads N]
kinsim validate-real REAL.pcd... [--out DIR] [--noise kinect|kinect-fast | --noise-profile P]
                     [--seed S] [--threads N]
kinsim noise fit REAL.pcd... --out PROFILE.yaml [--model kinect|kinect-fast] [--rounds N]
                 [--seed S] [--threads N]
kinsim motion PREV.pcd CUR.pcd --out DIR [--threads N] [detector options, see --help]
kinsim validate-motion [SCENE.yaml] [--out DIR] [--golden FILE] [--pictures] [--threads N]
                       [render and detector options, see --help]
kinsim experiment caran|shapes|retrieval|tabletop|online [--out DIR] [--full] [--seed S]
                  [--threads N] [--quiet]
kinsim golden check|update [--fast] [--case NAME]... [--golden-dir DIR] [--threads N] [--list]
kinsim train SPEC.yaml --out MODEL [--data DIR] [--split NAME]... [--folds N] [--threads N]
kinsim classify MODEL CLOUD.pcd [--min-cluster N] [--threads N]
kinsim recognize MODEL CLOUD.pcd [--k N] [--nearest-distance] [--camera-pose X Y Z QW QX QY QZ]
                 [re-ranking options, see --help] [--threads N]
kinsim demo [--out DIR] [--threads N]
kinsim --help | --version | SUBCOMMAND --help
```

Without a scene, `render` uses the built-in default scene (a copy of `scenes/default.yaml`
compiled into the binary). Bad input — a missing or malformed file, an unknown YAML key, a wrong
type or value, a missing or broken mesh — stops with one line naming the file, line and cause,
exit status 1, and nothing written.

T
printf '```\n'
help_of
printf '```\n\n'

for name in $(help_of | subcommands_of); do
  section "$name"
  for sub in $(help_of "$name" | subcommands_of); do
    section "$name" "$sub"
  done
done
