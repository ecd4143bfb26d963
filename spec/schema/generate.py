#!/usr/bin/env python3
"""The JSON Schema of case files (draft-07), made from sph.v1.CaseSpec's descriptor: every field,
its type, its enum names, and its description from the comments of proto/sph/v1/case.proto
(where the units, ranges and defaults are written). Editors that read JSON Schema (VS Code's
YAML extension, IntelliJ, vim's coc-yaml) complete and check case files with it.

    generate.py DESCRIPTOR_SET OUT.json     DESCRIPTOR_SET: protoc --include_source_info output

CI regenerates it and fails when the committed spec/schema/case.schema.json differs.
"""
import json
import sys

from google.protobuf import descriptor_pb2

SCALARS = {
    descriptor_pb2.FieldDescriptorProto.TYPE_DOUBLE: {"type": "number"},
    descriptor_pb2.FieldDescriptorProto.TYPE_FLOAT: {"type": "number"},
    descriptor_pb2.FieldDescriptorProto.TYPE_INT32: {"type": "integer"},
    descriptor_pb2.FieldDescriptorProto.TYPE_INT64: {"type": "integer"},
    descriptor_pb2.FieldDescriptorProto.TYPE_UINT32: {"type": "integer", "minimum": 0},
    descriptor_pb2.FieldDescriptorProto.TYPE_UINT64: {"type": "integer", "minimum": 0},
    descriptor_pb2.FieldDescriptorProto.TYPE_SINT32: {"type": "integer"},
    descriptor_pb2.FieldDescriptorProto.TYPE_SINT64: {"type": "integer"},
    descriptor_pb2.FieldDescriptorProto.TYPE_BOOL: {"type": "boolean"},
    descriptor_pb2.FieldDescriptorProto.TYPE_STRING: {"type": "string"},
}
REPEATED = descriptor_pb2.FieldDescriptorProto.LABEL_REPEATED
MESSAGE = descriptor_pb2.FieldDescriptorProto.TYPE_MESSAGE
ENUM = descriptor_pb2.FieldDescriptorProto.TYPE_ENUM


def comments(file, path):
    """The leading and trailing comments of the element at `path` (SourceCodeInfo), as one line."""
    for loc in file.source_code_info.location:
        if list(loc.path) == path:
            text = " ".join(part.strip() for part in (loc.leading_comments, loc.trailing_comments) if part.strip())
            return " ".join(text.split())
    return ""


def main(descriptor_set, out):
    fds = descriptor_pb2.FileDescriptorSet()
    with open(descriptor_set, "rb") as f:
        fds.ParseFromString(f.read())
    definitions, enums, messages = {}, {}, {}
    for file in fds.file:
        prefix = "." + file.package
        for i, e in enumerate(file.enum_type):
            enums[f"{prefix}.{e.name}"] = (file, [5, i], e)
        stack = [(f"{prefix}.{m.name}", [4, i], m) for i, m in enumerate(file.message_type)]
        while stack:
            name, path, m = stack.pop()
            messages[name] = (file, path, m)
            stack += [(f"{name}.{n.name}", path + [3, j], n) for j, n in enumerate(m.nested_type)]
            for j, e in enumerate(m.enum_type):
                enums[f"{name}.{e.name}"] = (file, path + [4, j], e)

    def enum_schema(type_name):
        file, path, e = enums[type_name]
        values = [v.name for v in e.value]
        notes = [f"{v.name}: {c}" for k, v in enumerate(e.value) if (c := comments(file, path + [2, k]))]
        d = comments(file, path)
        return {"enum": values, "description": " ".join(x for x in [d, "; ".join(notes)] if x)}

    def field_schema(file, path, f):
        if f.type == MESSAGE:
            entry = messages[f.type_name][2]
            if entry.options.map_entry:
                value = next(x for x in entry.field if x.name == "value")
                return {"type": "object", "additionalProperties": field_schema(file, path, value)}
            s = {"$ref": "#/definitions/" + f.type_name.lstrip(".")}
        elif f.type == ENUM:
            s = enum_schema(f.type_name)
        else:
            s = dict(SCALARS[f.type])  # numbers finite: NaN and infinities are errors of a case
        if f.label == REPEATED:
            s = {"type": "array", "items": s}
        return s

    for name, (file, path, m) in sorted(messages.items()):
        if m.options.map_entry:
            continue
        props = {}
        for k, f in enumerate(m.field):
            s = field_schema(file, path + [2, k], f)
            d = comments(file, path + [2, k])
            if d:
                s = {**s, "description": d} if "$ref" not in s else {"allOf": [s], "description": d}
            props[f.name] = s
        schema = {"type": "object", "additionalProperties": False, "properties": props}
        d = comments(file, path)
        if d:
            schema["description"] = d
        # A oneof (not proto3's `optional`): at most one of its fields.
        groups = {}
        for f in m.field:
            if f.HasField("oneof_index") and not f.proto3_optional:
                groups.setdefault(f.oneof_index, []).append(f.name)
        exclusions = [{"not": {"required": [a, b]}} for g in groups.values() for i, a in enumerate(g) for b in g[i + 1:]]
        if exclusions:
            schema["allOf"] = exclusions
        definitions[name.lstrip(".")] = schema
    root = dict(definitions["sph.v1.CaseSpec"])
    root.update({
        "$schema": "http://json-schema.org/draft-07/schema#",
        "$id": "https://sph.invalid/schema/case.schema.json",
        "title": "sph case file (sph.v1.CaseSpec)",
        "definitions": definitions,
    })
    with open(out, "w", encoding="utf-8") as f:
        json.dump(root, f, indent=1, ensure_ascii=False, sort_keys=True)
        f.write("\n")


if __name__ == "__main__":
    if len(sys.argv) != 3:
        sys.exit("usage: generate.py DESCRIPTOR_SET OUT.json")
    main(sys.argv[1], sys.argv[2])
