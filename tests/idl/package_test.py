#!/usr/bin/env python3
"""stt_msgs is a well-formed ROS 2 interface package, checked without ROS 2 installed.

    package_test.py IDL_DIR                 check the package (exit 0 when well-formed)
    package_test.py IDL_DIR --mutations     also check that each known defect, planted in a
                                            copy of the package, is reported (a checker that
                                            passes everything would pass the first mode too)
    package_test.py IDL_DIR --ament-cmake   configure IDL_DIR with a stand-in ament/rosidl (no
                                            ROS 2 here) and check it calls
                                            rosidl_generate_interfaces on every msg/*.idl with
                                            DEPENDENCIES std_msgs builtin_interfaces

What rosidl needs and what the check enforces (rosidl_parser reads .idl directly):
  - package.xml format 3, name stt_msgs, build type ament_cmake, buildtool deps ament_cmake and
    rosidl_default_generators, deps std_msgs and builtin_interfaces, exec dep
    rosidl_default_runtime, member of rosidl_interface_packages;
  - every msg/<Name>.idl holds exactly one struct, named <Name>, in module stt_msgs::msg;
  - constants only in the module <Name>_Constants beside the struct;
  - includes in the form "<package>/msg/<Type>.idl", and only of std_msgs, builtin_interfaces and
    stt_msgs files that exist; no other preprocessor directive (no include guards: rosidl's
    grammar has none);
  - no extensibility annotation (rosidl's types are final; @appendable would diverge with an
    XCDR2 serializer);
  - every field carries a comment (its unit, "1" for counts and flags, or what the string is);
  - the STT_MSGS_TYPES list of CMakeLists.txt names exactly the files of msg/.
"""
import os
import re
import shutil
import subprocess
import sys
import tempfile
import xml.etree.ElementTree as ET

PACKAGE = "stt_msgs"
DEPENDENCIES = ("std_msgs", "builtin_interfaces")
BASIC_TYPES = {
    "boolean", "octet", "char", "wchar", "float", "double", "int8", "uint8", "int16", "uint16",
    "int32", "uint32", "int64", "uint64", "string", "wstring", "short", "long",
}


def check_package_xml(path):
    problems = []
    try:
        root = ET.parse(path).getroot()
    except (OSError, ET.ParseError) as e:
        return [f"package.xml: does not parse: {e}"]
    if root.tag != "package" or root.get("format") != "3":
        problems.append("package.xml: root must be <package format=\"3\">")

    def texts(tag):
        return [e.text.strip() for e in root.findall(tag) if e.text]

    if texts("name") != [PACKAGE]:
        problems.append(f"package.xml: <name> must be {PACKAGE}, is {texts('name')}")
    for dep in ("ament_cmake", "rosidl_default_generators"):
        if dep not in texts("buildtool_depend"):
            problems.append(f"package.xml: missing <buildtool_depend>{dep}")
    for dep in DEPENDENCIES:
        if dep not in texts("depend") and not (dep in texts("build_depend") and
                                               dep in texts("exec_depend")):
            problems.append(f"package.xml: missing <depend>{dep}")
    if "rosidl_default_runtime" not in texts("exec_depend") + texts("depend"):
        problems.append("package.xml: missing <exec_depend>rosidl_default_runtime")
    if "rosidl_interface_packages" not in texts("member_of_group"):
        problems.append("package.xml: missing <member_of_group>rosidl_interface_packages")
    if texts("export/build_type") != ["ament_cmake"]:
        problems.append("package.xml: <export><build_type> must be ament_cmake")
    for tag in ("version", "description", "maintainer", "license"):
        if not texts(tag):
            problems.append(f"package.xml: missing <{tag}>")
    return problems


TOKEN = re.compile(r'\s*(::|[A-Za-z_][A-Za-z0-9_]*|-?[0-9][0-9.eE+-]*|"[^"]*"|@|[{}();<>,=\[\]])')


def tokenize(code):
    tokens, pos = [], 0
    code = code.rstrip()
    while pos < len(code):
        m = TOKEN.match(code, pos)
        if not m:
            raise ValueError(f"unexpected text {code[pos:pos + 20]!r}")
        tokens.append(m.group(1))
        pos = m.end()
    return tokens


def strip_comments(text):
    text = re.sub(r"/\*.*?\*/", lambda m: "\n" * m.group(0).count("\n"), text, flags=re.S)
    return re.sub(r"//[^\n]*", "", text)


class Definitions:
    """What one IDL file defines: structs and constants with their enclosing module path."""

    def __init__(self):
        self.structs = []    # (module path, name, member type names)
        self.constants = []  # (module path, name)
        self.annotations = []


def parse(tokens):
    defs = Definitions()
    i = 0

    def expect(tok):
        nonlocal i
        if i >= len(tokens) or tokens[i] != tok:
            got = tokens[i] if i < len(tokens) else "end of file"
            raise ValueError(f"expected {tok!r}, got {got!r}")
        i += 1

    def scoped_name():
        nonlocal i
        name = tokens[i]
        i += 1
        while i < len(tokens) and tokens[i] == "::":
            name += "::" + tokens[i + 1]
            i += 2
        return name

    def type_spec():
        nonlocal i
        if tokens[i] == "sequence":
            i += 1
            expect("<")
            inner = type_spec()
            if tokens[i] == ",":
                i += 2
            expect(">")
            return inner
        if tokens[i] in ("unsigned",):
            i += 1
        return scoped_name()

    def annotations():
        nonlocal i
        while i < len(tokens) and tokens[i] == "@":
            defs.annotations.append(tokens[i + 1])
            i += 2
            if i < len(tokens) and tokens[i] == "(":
                depth = 0
                while True:
                    depth += tokens[i] == "("
                    depth -= tokens[i] == ")"
                    i += 1
                    if depth == 0:
                        break

    def body(path):
        nonlocal i
        while i < len(tokens) and tokens[i] != "}":
            annotations()
            kind = tokens[i]
            i += 1
            if kind == "module":
                name = tokens[i]
                i += 1
                expect("{")
                body(path + [name])
                expect("}")
                expect(";")
            elif kind == "struct":
                name = tokens[i]
                i += 1
                expect("{")
                members = []
                while tokens[i] != "}":
                    annotations()
                    members.append(type_spec())
                    i += 1  # member name
                    if tokens[i] == "[":
                        i += 3
                    expect(";")
                expect("}")
                expect(";")
                defs.structs.append(("::".join(path), name, members))
            elif kind == "const":
                type_spec()
                name = tokens[i]
                i += 1
                expect("=")
                i += 1
                expect(";")
                defs.constants.append(("::".join(path), name))
            else:
                raise ValueError(f"unexpected {kind!r} in module {'::'.join(path) or '(top)'}")

    body([])
    if i != len(tokens):
        raise ValueError(f"unexpected {tokens[i]!r} at the top level")
    return defs


def check_idl(idl_dir, path):
    name = os.path.splitext(os.path.basename(path))[0]
    where = f"msg/{name}.idl"
    problems = []
    with open(path, encoding="utf-8") as f:
        text = f.read()
    code_lines = []
    includes = []
    for number, line in enumerate(text.split("\n"), 1):
        stripped = line.strip()
        if stripped.startswith("#"):
            m = re.fullmatch(r'#include "([a-z_]+)/msg/([A-Za-z0-9]+)\.idl"', stripped)
            if not m:
                problems.append(f"{where}:{number}: preprocessor line rosidl does not accept: "
                                f"{stripped}")
            else:
                includes.append((m.group(1), m.group(2)))
            code_lines.append("")
        else:
            code_lines.append(line)
    try:
        defs = parse(tokenize(strip_comments("\n".join(code_lines))))
    except (ValueError, IndexError) as e:
        return problems + [f"{where}: does not parse: {e}"]

    if len(defs.structs) != 1:
        problems.append(f"{where}: holds {len(defs.structs)} structs, expected exactly one")
    for module, struct, members in defs.structs:
        if struct != name:
            problems.append(f"{where}: struct {struct} is not named after its file ({name})")
        if module != f"{PACKAGE}::msg":
            problems.append(f"{where}: struct {struct} is in module {module}, expected "
                            f"{PACKAGE}::msg")
        for member_type in members:
            if member_type in BASIC_TYPES:
                continue
            parts = member_type.split("::")
            if len(parts) != 3 or parts[1] != "msg":
                problems.append(f"{where}: member type {member_type} is not <package>::msg::<T>")
            elif (parts[0], parts[2]) not in includes:
                problems.append(f"{where}: member type {member_type} is used but "
                                f"\"{parts[0]}/msg/{parts[2]}.idl\" is not included")
    for module, constant in defs.constants:
        if module != f"{PACKAGE}::msg::{name}_Constants":
            problems.append(f"{where}: constant {constant} is in module {module}, expected "
                            f"{PACKAGE}::msg::{name}_Constants")
    for annotation in defs.annotations:
        if annotation in ("appendable", "mutable", "final", "extensibility"):
            problems.append(f"{where}: @{annotation}: rosidl's types are final, drop it")
    for package, included in includes:
        if package == PACKAGE:
            target = os.path.join(idl_dir, "msg", included + ".idl")
        elif package in DEPENDENCIES:
            target = os.path.join(idl_dir, "std", package, "msg", included + ".idl")
        else:
            problems.append(f"{where}: includes {package}/msg/{included}.idl, a package that "
                            f"is not a dependency")
            continue
        if not os.path.isfile(target):
            problems.append(f"{where}: includes {package}/msg/{included}.idl, which does not "
                            f"exist")

    # Every member line of the struct carries a comment.
    in_struct = False
    for number, line in enumerate(text.split("\n"), 1):
        code = line.split("//", 1)[0]
        if re.match(r"\s*struct\s+\w+\s*\{", code):
            in_struct = True
            continue
        if in_struct and re.match(r"\s*\}\s*;", code):
            in_struct = False
            continue
        if in_struct and ";" in code and "//" not in line:
            problems.append(f"{where}:{number}: field without a unit comment: {line.strip()}")
    return problems


def check_cmake_list(idl_dir, names):
    with open(os.path.join(idl_dir, "CMakeLists.txt"), encoding="utf-8") as f:
        text = f.read()
    m = re.search(r"set\(STT_MSGS_TYPES\s+([^)]*)\)", text)
    if not m:
        return ["CMakeLists.txt: no set(STT_MSGS_TYPES ...)"]
    listed = m.group(1).split()
    if sorted(listed) != sorted(names):
        return [f"CMakeLists.txt: STT_MSGS_TYPES {sorted(listed)} != msg/*.idl {sorted(names)}"]
    return []


def check_package(idl_dir):
    problems = check_package_xml(os.path.join(idl_dir, "package.xml"))
    msg_dir = os.path.join(idl_dir, "msg")
    files = sorted(f for f in os.listdir(msg_dir) if f.endswith(".idl"))
    if not files:
        problems.append("msg/: no .idl files")
    for f in files:
        problems += check_idl(idl_dir, os.path.join(msg_dir, f))
    problems += check_cmake_list(idl_dir, [os.path.splitext(f)[0] for f in files])
    return problems


def edit(path, old, new):
    with open(path, encoding="utf-8") as f:
        text = f.read()
    if old not in text:
        raise SystemExit(f"mutation set-up: {old!r} not in {path}")
    with open(path, "w", encoding="utf-8") as f:
        f.write(text.replace(old, new, 1))


# Each defect planted in a copy of the package, and a word the report must contain.
MUTATIONS = [
    ("struct renamed", "msg/PlantState.idl", "struct PlantState {", "struct Plant_State {",
     "not named after its file"),
    ("second struct in a file", "msg/PlantState.idl", "};  // module msg",
     "struct Extra {\n  double a;  // s\n};\n};  // module msg", "exactly one"),
    ("wrong module", "msg/Tube.idl", "module stt_msgs {", "module stt {", "expected stt_msgs::msg"),
    ("constant outside <Struct>_Constants", "msg/Tube.idl", "module Tube_Constants {\n",
     "module TubeConstants {\n", "Tube_Constants"),
    ("field without unit comment", "msg/Command.idl", "  double e1;                     // 1,",
     "  double e1;  //\n  double e2;\n  //", "unit comment"),
    ("@appendable", "msg/Health.idl", "struct Health {", "@appendable\nstruct Health {",
     "final"),
    ("include guard", "msg/PlantState.idl", "#include", "#ifndef X\n#include", "preprocessor"),
    ("include of a missing file", "msg/ObstacleEstimates.idl",
     '#include "stt_msgs/msg/ObstacleEstimate.idl"', '#include "stt_msgs/msg/Estimate.idl"',
     "not included"),
    ("dependency missing in package.xml", "package.xml", "<depend>std_msgs</depend>", "",
     "std_msgs"),
    ("not an interface package", "package.xml", "rosidl_interface_packages", "other_group",
     "member_of_group"),
    ("type missing from CMakeLists.txt", "CMakeLists.txt", "    SimEvent\n", "",
     "STT_MSGS_TYPES"),
]


def check_mutations(idl_dir):
    failures = []
    for label, rel, old, new, expected in MUTATIONS:
        with tempfile.TemporaryDirectory() as tmp:
            copy = os.path.join(tmp, "idl")
            shutil.copytree(idl_dir, copy)
            edit(os.path.join(copy, rel), old, new)
            problems = check_package(copy)
            if not any(expected in p for p in problems):
                failures.append(f"mutation '{label}' not reported as '{expected}': {problems}")
            else:
                print(f"ok: mutation '{label}' reported")
    return failures


FAKE_AMENT = {
    "ament_cmake/ament_cmakeConfig.cmake": """
set(ament_cmake_FOUND TRUE)
function(ament_package)
  file(APPEND ${STT_FAKE_LOG} "ament_package\\n")
endfunction()
function(ament_export_dependencies)
  list(JOIN ARGN " " args)
  file(APPEND ${STT_FAKE_LOG} "ament_export_dependencies ${args}\\n")
endfunction()
""",
    "rosidl_default_generators/rosidl_default_generatorsConfig.cmake": """
function(rosidl_generate_interfaces target)
  list(JOIN ARGN " " args)
  file(APPEND ${STT_FAKE_LOG} "rosidl_generate_interfaces ${target} ${args}\\n")
endfunction()
""",
    "std_msgs/std_msgsConfig.cmake": "",
    "builtin_interfaces/builtin_interfacesConfig.cmake": "",
}


def check_ament_cmake(idl_dir):
    with tempfile.TemporaryDirectory() as tmp:
        prefix = os.path.join(tmp, "prefix")
        for rel, text in FAKE_AMENT.items():
            path = os.path.join(prefix, "share", rel)
            os.makedirs(os.path.dirname(path), exist_ok=True)
            with open(path, "w", encoding="utf-8") as f:
                f.write(text)
        log = os.path.join(tmp, "calls.log")
        result = subprocess.run(
            ["cmake", "-S", idl_dir, "-B", os.path.join(tmp, "build"),
             f"-DCMAKE_PREFIX_PATH={prefix}", f"-DSTT_FAKE_LOG={log}"],
            capture_output=True, text=True)
        if result.returncode != 0:
            return [f"cmake with a stand-in ament failed:\n{result.stdout}\n{result.stderr}"]
        with open(log, encoding="utf-8") as f:
            calls = f.read().split("\n")
    problems = []
    generate = [c.split() for c in calls if c.startswith("rosidl_generate_interfaces")]
    if len(generate) != 1:
        return [f"expected one rosidl_generate_interfaces call, got {calls}"]
    args = generate[0][1:]
    files = sorted(f"msg/{f}" for f in os.listdir(os.path.join(idl_dir, "msg"))
                   if f.endswith(".idl"))
    if args[0] != PACKAGE:
        problems.append(f"rosidl_generate_interfaces target {args[0]}, expected {PACKAGE}")
    if "DEPENDENCIES" not in args:
        return problems + [f"rosidl_generate_interfaces without DEPENDENCIES: {args}"]
    split = args.index("DEPENDENCIES")
    if sorted(args[1:split]) != files:
        problems.append(f"rosidl_generate_interfaces files {args[1:split]} != {files}")
    if sorted(args[split + 1:]) != sorted(DEPENDENCIES):
        problems.append(f"rosidl_generate_interfaces DEPENDENCIES {args[split + 1:]}")
    if "ament_package" not in calls:
        problems.append("ament_package() not called")
    if not any(c.startswith("ament_export_dependencies") and "rosidl_default_runtime" in c
               for c in calls):
        problems.append("rosidl_default_runtime not exported")
    if not problems:
        print("ok: the ament branch generates every msg/*.idl with std_msgs, builtin_interfaces")
    return problems


def main():
    if len(sys.argv) < 2 or not os.path.isdir(sys.argv[1]):
        print(__doc__)
        return 2
    idl_dir = sys.argv[1]
    problems = check_package(idl_dir)
    if not problems:
        print(f"ok: {idl_dir} is a well-formed ROS 2 interface package")
    if "--mutations" in sys.argv[2:]:
        problems += check_mutations(idl_dir)
    if "--ament-cmake" in sys.argv[2:]:
        problems += check_ament_cmake(idl_dir)
    for p in problems:
        print(f"FAIL: {p}")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
