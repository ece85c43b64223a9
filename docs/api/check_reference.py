"""After Doxygen: every class and free function of the engine's public headers has a line
saying what it is (a brief or detailed description in the reference's XML).

usage: check_reference.py XML_DIR
"""
import os
import sys
import xml.etree.ElementTree as ET


def described(element):
    return any("".join(element.find(tag).itertext()).strip()
               for tag in ("briefdescription", "detaileddescription")
               if element.find(tag) is not None)


def where(element):
    loc = element.find("location")
    return f"{loc.get('file')}:{loc.get('line')}" if loc is not None else "?"


def main():
    xml_dir = sys.argv[1]
    index = ET.parse(os.path.join(xml_dir, "index.xml")).getroot()
    missing, classes, functions = [], 0, 0
    for compound in index.findall("compound"):
        kind = compound.get("kind")
        if kind not in ("class", "struct", "namespace"):
            continue
        root = ET.parse(os.path.join(xml_dir, compound.get("refid") + ".xml")).getroot()
        for definition in root.findall("compounddef"):
            name = definition.find("compoundname").text
            if kind in ("class", "struct"):
                if definition.get("prot", "public") != "public":
                    continue
                classes += 1
                if not described(definition):
                    missing.append(f"{where(definition)}: {kind} {name} has no line saying what it is")
                continue
            for member in definition.iter("memberdef"):
                if member.get("kind") != "function":
                    continue
                functions += 1
                if not described(member):
                    missing.append(f"{where(member)}: function {name}::{member.find('name').text} "
                                   "has no line saying what it is")
    for line in sorted(missing):
        print(line)
    if missing:
        print(f"{len(missing)} classes and free functions without a line (a // comment right "
              "above the declaration)")
        sys.exit(1)
    print(f"API reference: {classes} classes and {functions} free functions, each described")


if __name__ == "__main__":
    main()
