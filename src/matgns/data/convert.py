"""Convert whole datasets between matgns HDF5 (`{split}.h5`) and the reference GNS format (`{split}.npz`).

    python -m matgns.data.convert to-npz data/friction_cpu              # -> data/friction_cpu/npz/
    python -m matgns.data.convert to-hdf5 path/to/cbgeo_npz data/mine --allow-pickle

Both directions carry ``metadata.json`` (bounds, sequence length, connectivity radius, dt, statistics).
"""

from __future__ import annotations

import argparse
import os
import shutil
from collections.abc import Sequence
from pathlib import Path

from matgns.data.npz_format import MATERIAL_FEATURES, export_npz, iter_npz, load_metadata_json
from matgns.data.store import TrajectoryStore, assemble_split, write_metadata_json, write_part

SPLITS = ("train", "valid", "test")


def default_material_feature(metadata: dict) -> str:
    """The material scalar the reference format carries: cohesion for cohesion sets, else tan(phi)."""
    return "cohesion" if metadata.get("vary") == "cohesion" else "tan_phi"


def hdf5_to_npz(
    dataset_dir: str | os.PathLike[str],
    out_dir: str | os.PathLike[str] | None = None,
    *,
    material_feature: str | None = None,
    format: str = "reference",
) -> Path:
    """Write ``{split}.npz`` + ``metadata.json`` (default folder: ``dataset_dir/npz``); returns that folder."""
    source = Path(dataset_dir)
    target = Path(out_dir) if out_dir is not None else source / "npz"
    files = [source / f"{s}.h5" for s in SPLITS if (source / f"{s}.h5").exists()]
    if not files:
        raise FileNotFoundError(f"{source} holds no split file ({', '.join(f'{s}.h5' for s in SPLITS)})")
    for path in files:
        with TrajectoryStore(path) as store:
            feature = material_feature or default_material_feature(store.metadata)
            export_npz(iter(store), target / f"{path.stem}.npz", material_feature=feature, format=format,
                       metadata=store.metadata)  # fmt: skip
    return target


def npz_to_hdf5(
    npz_dir: str | os.PathLike[str],
    out_dir: str | os.PathLike[str],
    *,
    allow_pickle: bool = False,
    material_feature: str = "tan_phi",
) -> dict[str, Path]:
    """Import a reference dataset folder (``{split}.npz`` + ``metadata.json``) as matgns split files.

    Each trajectory is validated on the way in (shapes, NaN, frame count) and written atomically; the
    metadata (including the reference statistics) is kept as it is.
    """
    source, target = Path(npz_dir), Path(out_dir)
    metadata = load_metadata_json(source / "metadata.json")
    splits = [s for s in SPLITS if (source / f"{s}.npz").exists()]
    if not splits:
        raise FileNotFoundError(f"{source} holds no split file ({', '.join(f'{s}.npz' for s in SPLITS)})")
    parts = target / "parts"
    files = {}
    for split in splits:
        names = []
        for traj in iter_npz(source / f"{split}.npz", allow_pickle=allow_pickle, material_feature=material_feature,
                             metadata=metadata):  # fmt: skip
            write_part(parts / split, traj)
            names.append(traj.name)
        files[split] = assemble_split(parts / split, names, target / f"{split}.h5", metadata)
    write_metadata_json(target / "metadata.json", metadata)
    shutil.rmtree(parts, ignore_errors=True)
    return files


def main(argv: Sequence[str] | None = None) -> None:
    parser = argparse.ArgumentParser(prog="python -m matgns.data.convert", description=__doc__.split("\n")[0])
    sub = parser.add_subparsers(dest="command", required=True)
    to_npz = sub.add_parser("to-npz", help="matgns HDF5 dataset folder -> reference .npz folder")
    to_npz.add_argument("dataset_dir")
    to_npz.add_argument("--out", default=None, help="default: DATASET_DIR/npz")
    to_npz.add_argument("--material-feature", choices=MATERIAL_FEATURES, default=None)
    to_npz.add_argument("--format", choices=("reference", "plain"), default="reference")
    to_hdf5 = sub.add_parser("to-hdf5", help="reference .npz folder -> matgns HDF5 dataset folder")
    to_hdf5.add_argument("npz_dir")
    to_hdf5.add_argument("out_dir")
    to_hdf5.add_argument("--allow-pickle", action="store_true", help="reference files hold pickled tuples")
    to_hdf5.add_argument("--material-feature", choices=MATERIAL_FEATURES, default="tan_phi")
    args = parser.parse_args(argv)
    if args.command == "to-npz":
        out = hdf5_to_npz(args.dataset_dir, args.out, material_feature=args.material_feature, format=args.format)
        print(f"wrote {out}")
    else:
        files = npz_to_hdf5(args.npz_dir, args.out_dir, allow_pickle=args.allow_pickle,
                            material_feature=args.material_feature)  # fmt: skip
        print("wrote " + ", ".join(str(p) for p in files.values()))


if __name__ == "__main__":
    main()
