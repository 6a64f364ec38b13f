#!/usr/bin/env python3
"""Lists the file-local names (anonymous namespace or `static` at file scope) that two or more
.cc files of one library define: a unity build (MANNEQUIN_UNITY_BUILD) puts a library's files
into one translation unit per batch, where such a pair is a redefinition or, with other
parameters, an overload. Each pair needs one of its files in MANNEQUIN_NO_UNITY_SOURCES
(cmake/MannequinTargets.cmake) or distinct names. A heuristic on the house style (helpers at
column 0 inside `namespace {`), so it can miss a name; the unity build refuses a missed
redefinition, not a missed overload.

  python3 scripts/unity_collisions.py [--all]   # from the repository root

Prints each name still defined by two files that share batches (--all: every such name, the
files kept out included) and exits 1 if there is one (CTest: UnityBuild.FileLocalNamesDiffer).
"""
import collections
import glob
import re
import sys

FOLDERS = ['app', 'body', 'batch', 'calib', 'retarget', 'kinematics', 'workflows', 'io']
NOT_A_NAME = r'(?!(?:return|if|for|while|switch|else|case|auto|default|namespace|using|template)\b)'
QUALIFIERS = r'(?:static\s+|inline\s+|constexpr\s+|const\s+)*'
TYPE = re.compile(r'^' + QUALIFIERS + r'(?:struct|class|enum(?: class)?)\s+(\w+)')
DEFINITION = re.compile(r'^' + NOT_A_NAME + QUALIFIERS + r'[\w:<>,\*& ]+?[ \*&](\w+)\s*(?:\(|=|\[|\{|;)')
ALIAS = re.compile(r'^using\s+(\w+)\s*=')


def file_local_names(path):
    names = set()
    anonymous = False
    for line in open(path, encoding='utf-8'):
        if re.match(r'^namespace\s*\{', line):
            anonymous = True
        elif re.match(r'^\}\s*//\s*namespace\s*$', line):
            anonymous = False
        elif (anonymous or line.startswith('static ')) and re.match(r'^[A-Za-z]', line):
            m = TYPE.match(line) or DEFINITION.match(line) or ALIAS.match(line)
            if m:
                names.add(m.group(1))
    return names


def cmake_list(text, variable):
    m = re.search(r'set\(' + variable + r'\b(.*?)\)', re.sub(r'#[^\n]*', '', text), re.S)
    return set(m.group(1).split()) if m else set()


def main():
    show_all = '--all' in sys.argv[1:]
    targets = open('cmake/MannequinTargets.cmake', encoding='utf-8').read()
    kept_out = cmake_list(targets, 'MANNEQUIN_NO_UNITY_SOURCES')
    per_file_folders = {'io/' + lib[3:] if lib.startswith('io_') else lib
                        for lib in cmake_list(targets, 'MANNEQUIN_NO_UNITY_LIBRARIES')}
    folders = FOLDERS + sorted(d.rstrip('/') for d in glob.glob('io/*/'))
    clashes = 0
    for folder in folders:
        defined_in = collections.defaultdict(list)
        for f in sorted(glob.glob(folder + '/*.cc')):
            if show_all or (f not in kept_out and folder not in per_file_folders):
                for name in file_local_names(f):
                    defined_in[name].append(f)
        for name, where in sorted(defined_in.items()):
            if len(where) > 1:
                clashes += 1
                print(f'{folder}: {name} in {" ".join(where)}')
    return 1 if clashes and not show_all else 0


if __name__ == '__main__':
    sys.exit(main())
