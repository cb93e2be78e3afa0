"""Writes a wheel (PEP 427) from a staged folder: .dist-info with METADATA, WHEEL,
entry_points.txt and RECORD (sha256 of every file), file modes kept so the program stays
executable."""
import base64
import hashlib
import pathlib
import sys
import sysconfig
import zipfile


def tag():
    """This interpreter's tag, e.g. cp311-cp311-linux_x86_64: the extension is built for it."""
    impl = f"cp{sys.version_info.major}{sys.version_info.minor}"
    abi = impl + (getattr(sys, "abiflags", "") or "")
    platform = sysconfig.get_platform().replace("-", "_").replace(".", "_")
    return f"{impl}-{abi}-{platform}"


def metadata(project, version, readme_text):
    lines = ["Metadata-Version: 2.1", f"Name: {project['name']}", f"Version: {version}"]
    if "description" in project:
        lines.append(f"Summary: {project['description']}")
    if "text" in project.get("license", {}):
        lines.append(f"License: {project['license']['text']}")
    if "requires-python" in project:
        lines.append(f"Requires-Python: {project['requires-python']}")
    lines += [f"Requires-Dist: {d}" for d in project.get("dependencies", [])]
    if readme_text:
        lines.append("Description-Content-Type: text/markdown")
        return "\n".join(lines) + "\n\n" + readme_text
    return "\n".join(lines) + "\n"


def entry_points(project):
    scripts = project.get("scripts", {})
    return "[console_scripts]\n" + "".join(f"{k} = {v}\n" for k, v in scripts.items()) if scripts else ""


def write_dist_info(folder, name, version, metadata_text, entry_points_text, license_file=None):
    """Writes NAME-VERSION.dist-info (without RECORD) into folder; returns its path."""
    info = pathlib.Path(folder) / f"{name}-{version}.dist-info"
    info.mkdir(parents=True, exist_ok=True)
    (info / "METADATA").write_text(metadata_text)
    (info / "WHEEL").write_text(f"Wheel-Version: 1.0\nGenerator: swarmbox_build\nRoot-Is-Purelib: false\n"
                                f"Tag: {tag()}\n")
    if entry_points_text:
        (info / "entry_points.txt").write_text(entry_points_text)
    if license_file and pathlib.Path(license_file).exists():
        (info / "LICENSE").write_bytes(pathlib.Path(license_file).read_bytes())
    return info


def _digest(data):
    return "sha256=" + base64.urlsafe_b64encode(hashlib.sha256(data).digest()).rstrip(b"=").decode()


def pack(root, wheel_directory, name, version):
    """Zips everything under root (which holds the .dist-info) into the wheel; returns its file name."""
    root = pathlib.Path(root)
    info = f"{name}-{version}.dist-info"
    filename = f"{name}-{version}-{tag()}.whl"
    files = sorted(p for p in root.rglob("*") if p.is_file() and p.relative_to(root).parts[0] != "_install")
    # the .dist-info last, as the spec recommends; RECORD lists itself without a hash
    files.sort(key=lambda p: p.relative_to(root).parts[0] == info)
    record = []
    with zipfile.ZipFile(pathlib.Path(wheel_directory) / filename, "w", zipfile.ZIP_DEFLATED) as z:
        for path in files:
            arcname = path.relative_to(root).as_posix()
            if arcname == f"{info}/RECORD":
                continue
            data = path.read_bytes()
            entry = zipfile.ZipInfo(arcname, date_time=(1980, 1, 1, 0, 0, 0))  # reproducible
            entry.external_attr = (path.stat().st_mode & 0o777 | 0o100000) << 16
            entry.compress_type = zipfile.ZIP_DEFLATED
            z.writestr(entry, data)
            record.append(f"{arcname},{_digest(data)},{len(data)}")
        record.append(f"{info}/RECORD,,")
        entry = zipfile.ZipInfo(f"{info}/RECORD", date_time=(1980, 1, 1, 0, 0, 0))
        entry.external_attr = 0o100644 << 16
        z.writestr(entry, "\n".join(record) + "\n", zipfile.ZIP_DEFLATED)
    return filename
