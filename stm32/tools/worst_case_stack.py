#!/usr/bin/env python3
"""Worst-case stack of a firmware image, from GCC's own stack and call-graph records.

Method: every object is compiled with -fstack-usage -fcallgraph-info=su, so each .ci file lists
the functions it defines with their frame size and every call they make. The call graph is
walked from Reset_Handler and from every handler in the image's vector table; the worst case is
the deepest path from reset plus the deepest single handler with its exception frame (108 bytes:
the FPU's extended frame with alignment), since every interrupt runs at one priority and handlers
never nest (stm32/chip/include/hil/stm32/chip/cpu.hpp). An indirect call may reach any function
that a vtable in the image points to (the core's only indirect calls are virtual), or a static
constructor. Recursion over direct calls fails the analysis; the indirect calls'
over-approximation also makes paths that enter a function twice, which the firmware never takes
(it does not recurse at all), so those are not counted. Functions
without a .ci record (library functions such as memcpy, aliases the compiler made of identical
functions, destructors) are read from the image's disassembly: their
pushes and stack adjustments, and the calls they make. Recursion, or a frame GCC calls unbounded,
fails the analysis instead of giving a number.

usage: worst_case_stack.py IMAGE.elf BUDGET_BYTES CI_DIR...
"""
import os
import re
import struct
import subprocess
import sys

EXCEPTION_FRAME_BYTES = 108
INDIRECT = "__indirect_call"


def read_elf_symbols(path):
    """(functions by name -> address, bytes at address reader) from an ELF32 little-endian file."""
    data = open(path, "rb").read()
    shoff, = struct.unpack_from("<I", data, 0x20)
    shentsize, shnum, shstrndx = struct.unpack_from("<HHH", data, 0x2E)
    sections = [struct.unpack_from("<IIIIIIIIII", data, shoff + i * shentsize) for i in range(shnum)]
    symbols = []
    for sh in sections:
        if sh[1] != 2:  # SHT_SYMTAB
            continue
        strtab = sections[sh[6]]
        for at in range(sh[4], sh[4] + sh[5], 16):
            name_off, value, size, info, _, _ = struct.unpack_from("<IIIBBH", data, at)
            end = data.index(b"\0", strtab[4] + name_off)
            symbols.append((data[strtab[4] + name_off:end].decode(), value, size, info & 0xF))

    def read_word(address):
        for sh in sections:
            if sh[1] == 1 and sh[3] <= address < sh[3] + sh[5]:  # SHT_PROGBITS
                return struct.unpack_from("<I", data, sh[4] + address - sh[3])[0]
        return None

    return symbols, read_word


def parse_ci(directories):
    frames, calls = {}, {}
    node = re.compile(r'node: \{ title: "([^"]+)" label: "(.*?)"( shape|\s*\})')
    edge = re.compile(r'edge: \{ sourcename: "([^"]+)" targetname: "([^"]+)"')
    for directory in directories:
        for root, _, files in os.walk(directory):
            for name in files:
                if not name.endswith(".ci"):
                    continue
                text = open(os.path.join(root, name), errors="replace").read()
                # Functions local to a file (static, inline, templates) carry "FILE:" first;
                # mangled names never contain a colon.
                for title, label, _ in node.findall(text):
                    title = title.rsplit(":", 1)[-1]
                    found = re.search(r"\\n(\d+) bytes \(([a-z,]+)\)$", label)
                    if found:
                        qualifier = found.group(2)
                        if qualifier == "dynamic":
                            sys.exit(f"worst_case_stack: {title} has an unbounded frame (alloca or a VLA)")
                        frames[title] = int(found.group(1))
                for source, target in edge.findall(text):
                    calls.setdefault(source.rsplit(":", 1)[-1], set()).add(target.rsplit(":", 1)[-1])
    return frames, calls


def library_functions(image, names):
    """Frames and calls of the image's functions the .ci files do not describe, from the
    disassembly: register pushes and stack adjustments, and branches to other functions."""
    text = subprocess.run(["arm-none-eabi-objdump", "-d", "--no-show-raw-insn", image],
                          check=True, capture_output=True, text=True).stdout
    frames, calls, current = {}, {}, None
    for line in text.splitlines():
        header = re.match(r"^[0-9a-f]+ <(.+)>:$", line)
        if header:
            current = header.group(1) if header.group(1) in names else None
            if current:
                frames[current], calls[current] = 0, set()
            continue
        if not current:
            continue
        push = re.search(r"\b(push|stmdb\s+sp!,)\s*\{([^}]*)\}", line)
        if push:
            frames[current] += 4 * len(expand_registers(push.group(2)))
        vpush = re.search(r"\bvpush\s*\{([^}]*)\}", line)
        if vpush:
            frames[current] += 8 * len(expand_registers(vpush.group(1)))
        sub = re.search(r"\bsub(?:\.w)?\s+sp, (?:sp, )?#(\d+)", line)
        if sub:
            frames[current] += int(sub.group(1))
        call = re.search(r"\b(?:bl|b\.w|b)\s+[0-9a-f]+ <([^+>]+)>", line)
        if call and call.group(1) != current:
            calls[current].add(call.group(1))
    return frames, calls


def check_no_direct_recursion(frames, calls):
    state = {}

    def visit(function, chain):
        state[function] = "open"
        for target in calls.get(function, ()):
            if target == INDIRECT or target not in frames:
                continue
            if state.get(target) == "open":
                sys.exit("worst_case_stack: recursion: " + " -> ".join(chain + [target]))
            if target not in state:
                visit(target, chain + [target])
        state[function] = "done"

    for function in list(frames):
        if function not in state:
            visit(function, [function])


def expand_registers(text):
    registers = []
    for part in text.replace(" ", "").split(","):
        span = re.match(r"([a-z]+)(\d+)-[a-z]+(\d+)", part)
        registers += [part] if not span else [f"{span.group(1)}{i}" for i in range(int(span.group(2)), int(span.group(3)) + 1)]
    return registers


def main():
    image, budget, directories = sys.argv[1], int(sys.argv[2]), sys.argv[3:]
    symbols, read_word = read_elf_symbols(image)
    in_image = {name for name, _, _, kind in symbols if kind == 2}  # STT_FUNC
    by_address = {value & ~1: name for name, value, _, kind in symbols if kind == 2}
    frames, calls = parse_ci(directories)
    # Identical functions folded into one (-fipa-icf) share an address: one record serves all.
    names_at = {}
    for name, value, _, kind in symbols:
        if kind == 2:
            names_at.setdefault(value & ~1, []).append(name)
    for names in names_at.values():
        known = next((n for n in names if n in frames), None)
        for name in names:
            if known and name not in frames:
                frames[name], calls[name] = frames[known], calls.get(known, set())
    lib_frames, lib_calls = library_functions(image, in_image - set(frames))
    frames.update(lib_frames)
    for name, targets in lib_calls.items():
        calls.setdefault(name, set()).update(targets)

    # What an indirect call may reach: every function a vtable in the image points to, and the
    # static constructors that reset runs from .init_array.
    indirect = set()
    for name, value, size, _ in symbols:
        if name.startswith("_ZTV"):
            first, end = value + 8, value + size  # past offset-to-top and typeinfo
        elif name == "__init_array_start":
            first = value
            end = next(v for n, v, _, _ in symbols if n == "__init_array_end")
        else:
            continue
        for at in range(first, end, 4):
            target = by_address.get((read_word(at) or 0) & ~1)
            if target:
                indirect.add(target)

    check_no_direct_recursion(frames, calls)
    memo, path = {}, []

    def depth(function):
        """(bytes, chain) of the deepest path from `function`, or None where the path would
        re-enter a function: with direct recursion refused below, only the indirect calls'
        over-approximation makes such paths, and the firmware never takes them."""
        key = (function, frozenset(path))
        if key in memo:
            return memo[key]
        if function in path:
            return None
        if function not in frames:
            if function in in_image:
                sys.exit(f"worst_case_stack: no stack record for {function}")
            return (0, [])  # not linked: a call the linker removed with its caller
        path.append(function)
        targets = set(calls.get(function, ()))
        if INDIRECT in targets:
            targets = (targets - {INDIRECT}) | indirect
        best = (0, [])
        for target in targets:
            below = depth(target)
            if below is not None and below[0] > best[0]:
                best = below
        path.pop()
        memo[key] = (frames[function] + best[0], [function] + best[1])
        return memo[key]

    vectors = next(value for name, value, _, _ in symbols if name == "hil_vector_table")
    handlers = set()
    for entry in range(2, 16 + 82):
        target = by_address.get((read_word(vectors + 4 * entry) or 0) & ~1)
        if target:
            handlers.add(target)
    reset_bytes, reset_chain = depth("Reset_Handler")
    handler = max(((depth(h)[0], h) for h in handlers if h != "Reset_Handler"), default=(0, "none"))
    worst = reset_bytes + handler[0] + EXCEPTION_FRAME_BYTES
    demangle = subprocess.run(["arm-none-eabi-c++filt"], input="\n".join(reset_chain), check=True,
                              capture_output=True, text=True).stdout.split("\n")
    print(f"worst-case stack {worst} bytes of a {budget}-byte budget: reset path {reset_bytes} "
          f"+ deepest handler {handler[1]} {handler[0]} + exception frame {EXCEPTION_FRAME_BYTES}")
    print("  deepest path from reset: " + " > ".join(f.split("(")[0] for f in demangle if f))
    if worst > budget:
        sys.exit(f"worst_case_stack: {worst} bytes exceed the {budget}-byte stack budget")


if __name__ == "__main__":
    main()
