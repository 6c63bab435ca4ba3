#!/usr/bin/env python3
"""Writes the .meta file Unity needs beside every file and folder of the package (and of Assets/),
with a new random GUID, for the files that lack one; `--check` only reports what is missing or
duplicated and exits 1 if anything is. Unity ignores files without a .meta in a git or registry
install, and no editor runs here to write them, so this does what the editor would.

Folders whose names end in `~` (Documentation~, Samples~) are ignored by Unity and get none."""
import os
import re
import sys
import uuid

ROOTS = ["Packages/com.expressionbasis.generator", "Assets"]

FOLDER = """fileFormatVersion: 2
guid: {guid}
folderAsset: yes
DefaultImporter:
  externalObjects: {{}}
  userData: 
  assetBundleName: 
  assetBundleVariant: 
"""
SCRIPT = """fileFormatVersion: 2
guid: {guid}
MonoImporter:
  externalObjects: {{}}
  serializedVersion: 2
  defaultReferences: []
  executionOrder: 0
  icon: {{instanceID: 0}}
  userData: 
  assetBundleName: 
  assetBundleVariant: 
"""
ASMDEF = """fileFormatVersion: 2
guid: {guid}
AssemblyDefinitionImporter:
  externalObjects: {{}}
  userData: 
  assetBundleName: 
  assetBundleVariant: 
"""
TEXT = """fileFormatVersion: 2
guid: {guid}
TextScriptImporter:
  externalObjects: {{}}
  userData: 
  assetBundleName: 
  assetBundleVariant: 
"""
MANIFEST = """fileFormatVersion: 2
guid: {guid}
PackageManifestImporter:
  externalObjects: {{}}
  userData: 
  assetBundleName: 
  assetBundleVariant: 
"""
# The CSparse DLL: explicitly referenced (only asmdefs that name it see it), every platform.
PLUGIN = """fileFormatVersion: 2
guid: {guid}
PluginImporter:
  externalObjects: {{}}
  serializedVersion: 2
  iconMap: {{}}
  executionOrder: {{}}
  defineConstraints: []
  isPreloaded: 0
  isOverridable: 1
  isExplicitlyReferenced: 1
  validateReferences: 1
  platformData:
  - first:
      Any: 
    second:
      enabled: 1
      settings: {{}}
  userData: 
  assetBundleName: 
  assetBundleVariant: 
"""
DEFAULT = """fileFormatVersion: 2
guid: {guid}
DefaultImporter:
  externalObjects: {{}}
  userData: 
  assetBundleName: 
  assetBundleVariant: 
"""


def template(path):
    if os.path.isdir(path):
        return FOLDER
    name = os.path.basename(path)
    ext = os.path.splitext(name)[1].lower()
    if name == "package.json":
        return MANIFEST
    if ext == ".cs":
        return SCRIPT
    if ext in (".asmdef", ".asmref"):
        return ASMDEF
    if ext == ".dll":
        return PLUGIN
    if ext in (".md", ".txt", ".json", ".xml", ".html", ".csv", ".bytes", ".yaml"):
        return TEXT
    return DEFAULT


def assets(root):
    for dirpath, dirnames, filenames in os.walk(root):
        dirnames[:] = sorted(d for d in dirnames if not d.endswith("~") and not d.startswith("."))
        for d in dirnames:
            yield os.path.join(dirpath, d)
        for f in sorted(filenames):
            if f.endswith(".meta") or f.startswith("."):
                continue
            yield os.path.join(dirpath, f)


def main():
    check = "--check" in sys.argv
    top = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    os.chdir(top)
    missing, guids, problems = [], {}, []
    for root in ROOTS:
        if not os.path.isdir(root):
            continue
        for path in assets(root):
            meta = path + ".meta"
            if not os.path.exists(meta):
                missing.append(path)
                if not check:
                    with open(meta, "w", newline="\n") as f:
                        f.write(template(path).format(guid=uuid.uuid4().hex))
        for dirpath, dirnames, filenames in os.walk(root):
            dirnames[:] = [d for d in dirnames if not d.endswith("~")]
            for f in filenames:
                if not f.endswith(".meta"):
                    continue
                meta = os.path.join(dirpath, f)
                if not os.path.exists(meta[:-5]):
                    problems.append(f"orphan meta (its asset is gone): {meta}")
                m = re.search(r"^guid: ([0-9a-f]{32})\s*$", open(meta).read(), re.M)
                if not m:
                    problems.append(f"no 32-hex-digit guid in {meta}")
                    continue
                if m.group(1) in guids:
                    problems.append(f"duplicate guid {m.group(1)}: {meta} and {guids[m.group(1)]}")
                guids[m.group(1)] = meta
    if check:
        problems = [f"missing .meta for {p}" for p in missing] + problems
    elif missing:
        print(f"wrote {len(missing)} .meta files")
    for p in problems:
        print(p)
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
