"""Issue 24: the plant and the PI controller compiled from their C99 sources for x86-64 and arm64
macOS (zig: x86_64-macos, aarch64-macos) are 64-bit Mach-O dynamic libraries (MH_DYLIB) for the
right CPU (CPU_TYPE_X86_64, CPU_TYPE_ARM64) that export every FMI 2.0 function and no other
symbol (besides the two the linker defines in every dylib). The Mach-O header, load commands and symbol table (LC_SYMTAB, nlist_64) are parsed here,
with Python's struct module, from the file format (<mach-o/loader.h>, <mach-o/nlist.h>); llvm-nm
cross-checks the symbols when it is installed. No macOS machine runs these libraries here."""

from __future__ import annotations

import shutil
import struct
import subprocess

import pytest

import c_controller as cc
import c_plant
from test_c_plant_windows_wine import FMI2_FUNCTIONS

MH_MAGIC_64 = 0xFEEDFACF
MH_DYLIB = 6
CPU = {"x86_64-macos": 0x01000007, "aarch64-macos": 0x0100000C}  # CPU_ARCH_ABI64 | x86 / arm
LC_SYMTAB = 0x2
LC_CODE_SIGNATURE = 0x1D
N_EXT, N_TYPE, N_SECT = 0x01, 0x0E, 0x0E
LINKER_SYMBOLS = {"_mh_dylib_header", "__dso_handle"}  # (without the leading underscore)


def load_commands(data: bytes) -> list[int]:
    """The load command types of a 64-bit Mach-O file, in order."""
    ncmds = struct.unpack_from("<I", data, 16)[0]
    off, cmds = 32, []
    for _ in range(ncmds):
        cmd, cmdsize = struct.unpack_from("<II", data, off)
        cmds.append(cmd)
        off += cmdsize
    return cmds


def macho_exports(data: bytes) -> tuple[int, int, set[str]]:
    """(cputype, filetype, names of the external symbols defined in a section) of a Mach-O file."""
    magic, cputype, _sub, filetype, ncmds, _size, _flags, _res = struct.unpack_from("<IiiIIIII", data, 0)
    assert magic == MH_MAGIC_64, f"not a 64-bit little-endian Mach-O file (magic {magic:#x})"
    off, names = 32, set()
    for _ in range(ncmds):
        cmd, cmdsize = struct.unpack_from("<II", data, off)
        if cmd == LC_SYMTAB:
            symoff, nsyms, stroff, _strsize = struct.unpack_from("<IIII", data, off + 8)
            for k in range(nsyms):
                strx, ntype, nsect, _desc, _value = struct.unpack_from("<IBBHQ", data, symoff + 16 * k)
                if ntype & N_EXT and (ntype & N_TYPE) == N_SECT and nsect != 0:
                    end = data.index(b"\0", stroff + strx)
                    names.add(data[stroff + strx:end].decode())
        off += cmdsize
    return cputype, filetype, names


@pytest.mark.parametrize("target", ["x86_64-macos", "aarch64-macos"])
@pytest.mark.parametrize("model", ["TwoRoverPlant", "ClusterLpv_PI"])
def test_macos_library_is_a_dylib_exporting_fmi2(target, model, tool, tmp_path):
    out = tmp_path / f"{model}.dylib"
    if model == "TwoRoverPlant":
        c_plant.c_build(tool, target, out)
    else:
        cc.c_build(tool, target, out)
    cputype, filetype, names = macho_exports(out.read_bytes())
    assert filetype == MH_DYLIB, f"{out}: Mach-O file type {filetype}, not MH_DYLIB"
    assert cputype == CPU[target], f"{out}: CPU type {cputype:#x}, not {CPU[target]:#x}"
    # Mach-O names C symbols with a leading underscore; the static linker defines the image's
    # own header symbol and __dso_handle in every dylib
    exported = {n[1:] for n in names if n.startswith("_")} - LINKER_SYMBOLS
    assert exported == set(FMI2_FUNCTIONS), (sorted(set(FMI2_FUNCTIONS) - exported), sorted(exported - set(FMI2_FUNCTIONS)))
    # arm64 macOS loads no code without a signature: zig's linker signs ad hoc (LC_CODE_SIGNATURE)
    if target == "aarch64-macos":
        assert LC_CODE_SIGNATURE in load_commands(out.read_bytes()), f"{out}: no LC_CODE_SIGNATURE (arm64 macOS would refuse to load it)"
    nm = shutil.which("llvm-nm")
    if nm:
        text = subprocess.run([nm, "--extern-only", "--defined-only", str(out)], capture_output=True, text=True, check=True).stdout
        listed = {l.split()[-1] for l in text.splitlines() if l.strip()}
        assert {n[1:] for n in listed} - LINKER_SYMBOLS == exported
