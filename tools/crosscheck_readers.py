#!/usr/bin/env python3
"""Writes volumes with other tools' writers and checks that `volvis info --json` reads them right.

The writers: VTK's vtkXMLImageDataWriter (every compressor, encoding, header type and byte order),
nibabel (NIfTI-1 and NIfTI-2, .nii, .nii.gz, .hdr/.img, 4D, scaling, an affine with flipped axes),
pynrrd (raw, gzip, bzip2, ascii, detached, space directions) and SimpleITK (MetaImage .mha and .mhd,
compressed, with a direction). Each file holds known values; the script compares dims, spacing,
origin, direction, time steps and each field's min and max with what VolVis prints.

Set-up, once, beside the project:
    python3 -m venv ../vtkvenv && ../vtkvenv/bin/pip install -q vtk numpy nibabel pynrrd SimpleITK
Run from the project's root after `mvn -B package -DskipTests`:
    ../vtkvenv/bin/python tools/crosscheck_readers.py [--keep DIR]
It prints one line per file and exits 1 if any differs.
"""
import argparse
import json
import os
import subprocess
import sys
import tempfile

import numpy as np


def field(shape, dtype, seed):
    """A smooth field with a few NaN-free extremes, x fastest when flattened in Fortran order."""
    rng = np.random.default_rng(seed)
    z, y, x = np.meshgrid(*[np.linspace(-1, 1, n) for n in shape[::-1]], indexing="ij")
    v = np.exp(-3 * (x * x + 2 * y * y + 0.5 * z * z)) + 0.05 * rng.random(x.shape)
    if np.issubdtype(dtype, np.integer):
        info = np.iinfo(dtype)
        lo, hi = max(info.min, -30000), min(info.max, 30000)
        v = lo + (hi - lo) * (v - v.min()) / (v.max() - v.min())
    return v.astype(dtype)  # indexed [z, y, x]


def volvis_info(path):
    jar = os.path.join(os.path.dirname(__file__), "..", "target", "volvis.jar")
    r = subprocess.run(["java", "-jar", jar, "info", path, "--json"], capture_output=True, text=True)
    if r.returncode != 0:
        return None, r.stderr.strip()
    return json.loads(r.stdout), None


def compare(label, path, want):
    got, err = volvis_info(path)
    problems = []
    if got is None:
        problems.append("error: " + err)
    else:
        for key in ("dims", "spacing", "origin", "direction"):
            if key in want and not np.allclose(got[key], want[key], atol=1e-5, rtol=1e-6):
                problems.append(f"{key} {got[key]} != {want[key]}")
        if "steps" in want and got["timeSteps"] != want["steps"]:
            problems.append(f"steps {got['timeSteps']} != {want['steps']}")
        fields = {f["name"]: f for f in got["fields"]}
        for name, (lo, hi) in want["fields"].items():
            f = fields.get(name)
            if f is None:
                problems.append(f"no field {name} (has {list(fields)})")
                continue
            tol = 1e-6 * max(1.0, abs(lo), abs(hi))
            if abs(f["min"] - lo) > tol or abs(f["max"] - hi) > tol:
                problems.append(f"{name} range {f['min']}..{f['max']} != {lo}..{hi}")
    print(("ok   " if not problems else "FAIL ") + label + ("" if not problems else ": " + "; ".join(problems)))
    return not problems


def vtk_files(d):
    import vtk
    from vtk.util import numpy_support
    ok = True
    shape = (23, 17, 11)  # x, y, z
    arrays = {"density": field(shape, np.int16, 1), "temperature": field(shape, np.float32, 2),
              "mask": field(shape, np.uint8, 3)}
    vec = np.stack([field(shape, np.float64, s) for s in (4, 5, 6)], axis=-1)
    img = vtk.vtkImageData()
    img.SetExtent(3, 3 + shape[0] - 1, -2, -2 + shape[1] - 1, 0, shape[2] - 1)
    img.SetSpacing(0.5, 1.25, 2.0)
    img.SetOrigin(10, -4, 7)
    img.SetDirectionMatrix(0, -1, 0, 1, 0, 0, 0, 0, 1)
    for name, a in arrays.items():
        va = numpy_support.numpy_to_vtk(a.ravel(), deep=True)
        va.SetName(name)
        img.GetPointData().AddArray(va)
    vv = numpy_support.numpy_to_vtk(vec.reshape(-1, 3), deep=True)
    vv.SetName("velocity")
    img.GetPointData().AddArray(vv)
    first = np.array(img.GetPoint(0))
    want = {"dims": list(shape), "spacing": [0.5, 1.25, 2.0], "origin": list(first),
            "direction": [0, -1, 0, 1, 0, 0, 0, 0, 1],
            "fields": {n: (float(a.min()), float(a.max())) for n, a in arrays.items()}}
    mag = np.sqrt((vec.astype(np.float64) ** 2).sum(axis=-1))
    want["fields"]["velocity:1"] = (float(vec[..., 1].min()), float(vec[..., 1].max()))
    want["fields"]["velocity:magnitude"] = (float(np.float32(mag.min())), float(np.float32(mag.max())))
    compressors = {"none": None, "zlib": vtk.vtkZLibDataCompressor, "lz4": vtk.vtkLZ4DataCompressor,
                   "lzma": vtk.vtkLZMADataCompressor}
    for comp, cls in compressors.items():
        for mode in ("Ascii", "Binary", "Appended"):
            if mode == "Ascii" and comp != "none":
                continue
            for encode in ((False, True) if mode == "Appended" else (True,)):
                for header in ("UInt32", "UInt64"):
                    for order in ("Little", "Big"):
                        name = f"vtk-{comp}-{mode.lower()}{'-b64' if encode and mode == 'Appended' else ''}-{header}-{order}.vti"
                        w = vtk.vtkXMLImageDataWriter()
                        w.SetFileName(os.path.join(d, name))
                        w.SetInputData(img)
                        getattr(w, "SetDataModeTo" + mode)()
                        w.SetEncodeAppendedData(encode)
                        getattr(w, "SetHeaderTypeTo" + header)()
                        getattr(w, "SetByteOrderTo" + order + "Endian")()
                        if cls is None:
                            w.SetCompressor(None)
                        else:
                            w.SetCompressor(cls())
                        w.Write()
                        ok &= compare(name, os.path.join(d, name), want)
    # a series of three steps with a .pvd, as ParaView writes it
    pvd = ['<?xml version="1.0"?>', '<VTKFile type="Collection" version="0.1">', "<Collection>"]
    lo, hi = np.inf, -np.inf
    for s, t in enumerate((0.5, 1.0, 2.5)):
        im = vtk.vtkImageData()
        im.SetDimensions(*shape)
        a = (field(shape, np.float32, 10 + s) * (s + 1)).astype(np.float32)
        lo, hi = min(lo, float(a.min())), max(hi, float(a.max()))
        va = numpy_support.numpy_to_vtk(a.ravel(), deep=True)
        va.SetName("tev")
        im.GetPointData().AddArray(va)
        w = vtk.vtkXMLImageDataWriter()
        w.SetFileName(os.path.join(d, f"run_{s:04d}.vti"))
        w.SetInputData(im)
        w.Write()
        pvd.append(f'<DataSet timestep="{t}" part="0" file="run_{s:04d}.vti"/>')
    pvd += ["</Collection>", "</VTKFile>"]
    with open(os.path.join(d, "run.pvd"), "w") as f:
        f.write("\n".join(pvd))
    ok &= compare("run.pvd", os.path.join(d, "run.pvd"), {"dims": list(shape), "steps": 3, "fields": {"tev": (lo, hi)}})
    ok &= compare("run_*.vti (glob)", os.path.join(d, "run_*.vti"), {"dims": list(shape), "steps": 3, "fields": {"tev": (lo, hi)}})
    return ok


def nibabel_files(d):
    import nibabel as nib
    ok = True
    shape = (19, 13, 9)
    data = np.transpose(field(shape, np.int16, 7), (2, 1, 0))  # nibabel wants [x, y, z]
    affine = np.array([[-2.0, 0, 0, 90], [0, 2.5, 0, -126], [0, 0, 3.0, -72], [0, 0, 0, 1]])
    want = {"dims": list(shape), "spacing": [2.0, 2.5, 3.0], "origin": [90, -126, -72],
            "direction": [-1, 0, 0, 0, 1, 0, 0, 0, 1], "fields": {"NIFTI": (float(data.min()), float(data.max()))}}
    for cls, ext in ((nib.Nifti1Image, ".nii"), (nib.Nifti1Image, ".nii.gz"), (nib.Nifti2Image, ".nii"),
                     (nib.Nifti1Pair, ".hdr")):
        img = cls(data, affine)
        img.set_sform(affine, code=2)
        name = f"nibabel-{cls.__name__}{ext}"
        nib.save(img, os.path.join(d, name))
        ok &= compare(name, os.path.join(d, name), want)
    scaled = nib.Nifti1Image(data.astype(np.float32) * 0.25 + 3, affine)
    scaled.header.set_data_dtype(np.int16)  # nibabel picks slope and intercept to store floats as int16
    nib.save(scaled, os.path.join(d, "nibabel-scaled.nii"))
    back = nib.load(os.path.join(d, "nibabel-scaled.nii")).get_fdata()
    ok &= compare("nibabel-scaled.nii", os.path.join(d, "nibabel-scaled.nii"),
                  dict(want, fields={"NIFTI": (float(back.min()), float(back.max()))}))
    four = np.stack([data * (t + 1) for t in range(4)], axis=-1).astype(np.int32)
    nib.save(nib.Nifti1Image(four, affine), os.path.join(d, "nibabel-4d.nii.gz"))
    ok &= compare("nibabel-4d.nii.gz", os.path.join(d, "nibabel-4d.nii.gz"),
                  dict(want, steps=4, fields={"NIFTI": (float(four.min()), float(four.max()))}))
    return ok


def nrrd_files(d):
    import nrrd
    ok = True
    shape = (21, 14, 8)
    data = np.transpose(field(shape, np.float32, 8), (2, 1, 0))  # pynrrd wants [x, y, z] in Fortran order
    header = {"space": "left-posterior-superior", "space directions": np.diag([0.7, 0.8, 1.5])[[1, 0, 2]],
              "space origin": np.array([-5.0, 6.0, 7.0])}
    # axes permuted: grid x along world y, grid y along world x
    direction = [0, 1, 0, 1, 0, 0, 0, 0, 1]
    spacing = [0.8, 0.7, 1.5]
    for enc in ("raw", "gzip", "bzip2", "ascii"):
        for detached in (False, True):
            name = f"pynrrd-{enc}{'-detached.nhdr' if detached else '.nrrd'}"
            nrrd.write(os.path.join(d, name), data, dict(header, encoding=enc), detached_header=detached, index_order="F")
            ok &= compare(name, os.path.join(d, name), {"dims": list(shape), "spacing": spacing, "origin": [-5, 6, 7],
                                                       "direction": direction,
                                                       "fields": {"ImageFile" if detached else "ImageScalars":
                                                                  (float(data.min()), float(data.max()))}})
    return ok


def sitk_files(d):
    import SimpleITK as sitk
    ok = True
    shape = (15, 12, 10)
    arr = field(shape, np.uint16, 9)  # [z, y, x]
    img = sitk.GetImageFromArray(arr)
    img.SetSpacing((1.5, 0.75, 2.0))
    img.SetOrigin((3.0, -2.0, 1.0))
    d9 = (0, 0, 1, 1, 0, 0, 0, 1, 0)  # row major: grid x along world y, y along z, z along x
    img.SetDirection(d9)
    want = {"dims": list(shape), "spacing": [1.5, 0.75, 2.0], "origin": [3, -2, 1], "direction": list(d9),
            "fields": {"MetaImage": (float(arr.min()), float(arr.max()))}}
    for name, compress in (("sitk.mha", False), ("sitk-zlib.mha", True), ("sitk.mhd", False), ("sitk-zlib.mhd", True)):
        sitk.WriteImage(img, os.path.join(d, name), compress)
        ok &= compare(name, os.path.join(d, name), want)
    vec = sitk.Compose([sitk.Cast(img, sitk.sitkFloat32) * (k + 1) for k in range(3)])
    sitk.WriteImage(vec, os.path.join(d, "sitk-vector.mha"))
    a = sitk.GetArrayFromImage(vec)
    ok &= compare("sitk-vector.mha", os.path.join(d, "sitk-vector.mha"),
                  dict(want, fields={"MetaImage:2": (float(a[..., 2].min()), float(a[..., 2].max()))}))
    return ok


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--keep", help="write the files here and keep them")
    args = p.parse_args()
    d = args.keep or tempfile.mkdtemp(prefix="volvis-crosscheck-")
    os.makedirs(d, exist_ok=True)
    ok = True
    for writer in (vtk_files, nibabel_files, nrrd_files, sitk_files):
        ok &= writer(d)
    print("all files read right" if ok else "some files read wrong")
    sys.exit(0 if ok else 1)


if __name__ == "__main__":
    main()
