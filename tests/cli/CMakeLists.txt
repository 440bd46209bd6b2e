# The isoquad command line on generated files: exit codes and messages for good and bad input.
add_executable(cli_make_fixtures make_fixtures.cpp)
target_link_libraries(cli_make_fixtures PRIVATE isoquad_test_shapes)

set(F ${ISOQUAD_TEST_OUT}/cli)
file(MAKE_DIRECTORY ${F})
add_test(NAME cli_fixtures COMMAND cli_make_fixtures ${F})
set_tests_properties(cli_fixtures PROPERTIES FIXTURES_SETUP cli_files)

# cli_expect(NAME CODE REGEX ARGS...): `isoquad ARGS...` exits with CODE, output matches REGEX.
function(cli_expect name code regex)
  add_test(NAME cli_${name}
           COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/expect.sh ${code} ${regex} $<TARGET_FILE:isoquad> ${ARGN})
  set_tests_properties(cli_${name} PROPERTIES FIXTURES_REQUIRED cli_files)
endfunction()

# Command line.
cli_expect(help 0 "usage: isoquad <command>" --help)
cli_expect(inspect_help 0 "--family CSV.*" inspect --help)
cli_expect(inspect_help_lists_options 0 "--merge-tolerance DIST" inspect --help)
cli_expect(unknown_flag 2 "unknown option --frobnicate" inspect --frobnicate ${F}/cube.stl)
# A mistyped flag or command names the nearest valid one (edit distance, builder/cli/args.h).
cli_expect(unknown_flag_no_guess 2 "unknown option --frobnicate \\(see" inspect --frobnicate ${F}/cube.stl)
cli_expect(flag_typo_swap 2 "unknown option --angel. did you mean --angle\\?" inspect --angel 10 ${F}/cube.stl)
cli_expect(flag_typo_prefix 2 "unknown option --merge. did you mean --merge-tolerance\\?" inspect --merge 1 ${F}/cube.stl)
cli_expect(flag_typo_value 2 "unknown option --jsno. did you mean --json\\?" inspect --jsno=1 ${F}/cube.stl)
cli_expect(flag_typo_help 2 "unknown option --hlep. did you mean --help\\?" inspect --hlep)
cli_expect(flag_typo_rom 2 "unknown option --quantise16. did you mean --quantize16\\?" rom --quantise16 x)
cli_expect(command_typo 2 "unknown command 'evl'. did you mean 'eval'\\?" evl)
cli_expect(top_flag_typo 2 "unknown command '--verison'. did you mean '--version'\\?" --verison)
cli_expect(no_input 2 "give either FILE... or --family" inspect)
cli_expect(bad_angle 2 "--angle: 'abc' is not a finite number" inspect --angle abc ${F}/cube.stl)
cli_expect(output_needs_repair 2 "--output needs --repair" inspect --output ${F}/x.obj ${F}/cube.stl)

# Good meshes: the issue's done-when numbers through the CLI.
cli_expect(cube 0 "chi=2 genus=0.*\n.*12 curves \\(0 closed\\), 8 corners" inspect ${F}/cube.stl)
cli_expect(cube_ascii 0 "stl-ascii.*" inspect ${F}/cube_ascii.stl)
cli_expect(torus 0 "genus=1" inspect ${F}/torus.obj)
cli_expect(pants 0 "genus=0 boundaries=3" inspect ${F}/pants.ply)
cli_expect(plate 0 "chi=-2 genus=2" inspect ${F}/plate.off)
cli_expect(glb 0 "chi=2 genus=0" inspect ${F}/cube.glb)
cli_expect(gltf 0 "chi=2 genus=0" inspect ${F}/cube.gltf)
cli_expect(json 0 "\"genus\": 1" inspect --json ${F}/torus.obj)
cli_expect(quiet 0 "^$" inspect --quiet ${F}/torus.obj)
cli_expect(angle 0 "features  [1-9][0-9]* sharp edges" inspect --angle 10 ${F}/torus.obj)
cli_expect(quad_triangulated 0 "1 non-triangle faces triangulated" inspect ${F}/quad.obj)

# Unreadable, truncated, unknown.
cli_expect(missing 1 "missing.stl: cannot open" inspect ${F}/missing.stl)
cli_expect(truncated_stl 1 "truncated.stl: truncated binary STL: header says 192 triangles" inspect ${F}/truncated.stl)
cli_expect(truncated_ascii_stl 1 "truncated_ascii.stl: truncated ASCII STL" inspect ${F}/truncated_ascii.stl)
cli_expect(truncated_glb 1 "truncated.glb: unreadable GLB" inspect ${F}/truncated.glb)
cli_expect(empty 1 "empty.obj: empty file" inspect ${F}/empty.obj)
cli_expect(garbage_ply 1 "garbage.ply: truncated or corrupt: header claims 99999999 vertices" inspect ${F}/garbage.ply)
cli_expect(bad_index 1 "bad_index.obj: 1 faces use vertex indices outside" inspect ${F}/bad_index.obj)
cli_expect(unknown_format 1 "mesh.xyz: unknown mesh format" inspect ${F}/mesh.xyz)

# One defect each: exit 1, the file, the count and an example location.
cli_expect(nan 1 "nan.off: 1 vertices with NaN or infinite coordinates, e.g. vertex 1 at \\(nan" inspect ${F}/nan.off)
cli_expect(inf 1 "inf.stl: [0-9]+ vertices with NaN or infinite coordinates, e.g. vertex [0-9]+ at \\(.*inf" inspect ${F}/inf.stl)
cli_expect(zero_area 1 "zero_area.obj: 1 zero-area faces, e.g. face 3" inspect ${F}/zero_area.obj)
cli_expect(duplicate_faces 1 "duplicate_faces.obj: 1 duplicate faces, e.g. face 4 .* repeats face 2" inspect ${F}/duplicate_faces.obj)
cli_expect(duplicate_vertices 1 "duplicate_vertices.obj: 1 duplicate vertices.*e.g. v0 and v4" inspect ${F}/duplicate_vertices.obj)
cli_expect(non_manifold_edge 1 "non_manifold_edge.obj: 1 non-manifold edges .*edge \\(v0, v1\\) shared by 3 faces" inspect ${F}/non_manifold_edge.obj)
cli_expect(non_manifold_vertex 1 "non_manifold_vertex.obj: 1 non-manifold vertices, e.g. vertex 3" inspect ${F}/non_manifold_vertex.obj)
cli_expect(flipped 1 "flipped.obj: 3 edges where neighbouring faces disagree on orientation" inspect ${F}/flipped.obj)
cli_expect(two_components 1 "two_components.obj: 2 connected components" inspect ${F}/two_components.obj)
cli_expect(self_intersections 1 "self_intersecting.obj: [0-9]+ pairs of self-intersecting faces, e.g. faces" inspect ${F}/self_intersecting.obj)
cli_expect(strict_quads 1 "quad.obj: 1 non-triangle faces \\(refused: --strict\\)" inspect --strict ${F}/quad.obj)

# Repair: says what it changed; the fixed file then passes.
cli_expect(repair_flipped 0 "flipped faces to a consistent orientation: 1" inspect --repair ${F}/flipped.obj)
cli_expect(repair_duplicates 0 "removed duplicate faces: 1" inspect --repair ${F}/duplicate_faces.obj)
cli_expect(repair_vertices 0 "merged duplicate vertices: 1" inspect --repair ${F}/duplicate_vertices.obj)
cli_expect(repair_output 0 "wrote the repaired mesh" inspect --repair --output ${F}/repaired.obj ${F}/flipped.obj)
cli_expect(repaired_file_is_clean 0 "checks    ok" inspect ${F}/repaired.obj)
set_tests_properties(cli_repaired_file_is_clean PROPERTIES DEPENDS cli_repair_output)
cli_expect(repair_cannot_fix 1 "non_manifold_edge.obj: not written" inspect --repair --output ${F}/nm.obj ${F}/non_manifold_edge.obj)
cli_expect(merge_tolerance 0 "checks    ok" inspect --merge-tolerance 1e-9 ${F}/cube.stl)

# Families.
cli_expect(family 0 "consistent: every instance matches the reference fam_a.stl" inspect --family ${F}/family.csv)
cli_expect(family_json 0 "\"consistent\": true" inspect --json --family ${F}/family.csv)
cli_expect(family_differs 1 "instance 2 \\(row 3, fam_plate.stl\\): .*fam_plate.stl differs from the reference: genus 2, reference has 0" inspect --family ${F}/family_differs.csv)
cli_expect(family_bad_number 1 "family_bad_number.csv: line 3: column 2 \\(size\\): 'abc' is not a finite number" inspect --family ${F}/family_bad_number.csv)
cli_expect(family_bad_cells 1 "family_bad_cells.csv: line 2: 2 cells, the header has 3" inspect --family ${F}/family_bad_cells.csv)
cli_expect(family_bad_header 1 "family_bad_header.csv: line 1: header must start with 'mesh'" inspect --family ${F}/family_bad_header.csv)
cli_expect(family_missing_mesh 1 "instance 2 \\(row 3, not_there.stl\\): .*not_there.stl: cannot open" inspect --family ${F}/family_missing.csv)
cli_expect(family_missing_csv 1 "nope.csv: cannot open the family file" inspect --family ${F}/nope.csv)
