# One malformed instance per file; each breaks exactly one rule of FORMATS.md.
# file name -> regular expression the one-line error message must match (re.search).
# Where the rule concerns a field, the pattern names its path; always the rule and the value.
bad_date.yaml: 'invalid YAML value \(month must be in 1\.\.12\)'
base_zero.yaml: 'cost\.base: Input should be greater than 0 \(got 0\)'
binary.json: 'binary data \(a NUL byte\)'
bool_for_number.json: 'waypoints\[0\]\.radius: Input should be a valid number \(got True\)'
comment_only.yml: 'empty document'
correlation_minus_1_5.json: 'cost\.gaussians\[0\]\.correlation: Input should be greater than -1 \(got -1\.5\)'
correlation_one.yaml: 'cost\.gaussians\[0\]\.correlation: Input should be less than 1 \(got 1\)'
cost_not_mapping.yaml: 'cost: Input should be a valid dictionary.*\(got 1\)'
deep_nesting.json: 'nested too deeply'
deep_nesting.yaml: 'nested too deeply'
duplicate_key.json: "duplicate key 'size'; each key may appear once"
duplicate_key.yaml: "line 38 column 1: invalid YAML \\(duplicate key 'size'; each key may appear once\\)"
duplicate_key_nested.yaml: "line 8 column 3: invalid YAML \\(duplicate key 'speed'"
duplicate_vehicle_id.yaml: "vehicles\\[1\\]\\.id: 'uav1' repeats vehicles\\[0\\]\\.id; ids must be unique"
duplicate_waypoint_id.json: "waypoints\\[1\\]\\.id: 'w1' repeats waypoints\\[0\\]\\.id; ids must be unique"
empty.yaml: 'empty file'
forbidden_unknown_vehicle.yaml: "waypoints\\[1\\]\\.forbidden_vehicles\\[0\\]: 'uav3' is not a vehicle id"
forbidden_vehicles_string.json: "waypoints\\[1\\]\\.forbidden_vehicles: must be a list \\(got 'uav2'\\)"
heading_range_string.yaml: "waypoints\\[0\\]\\.heading: must be a list \\(got '0-90'\\)"
heading_string.json: "vehicles\\[0\\]\\.heading: Input should be a valid number \\(got 'north'\\)"
height_negative.json: 'cost\.gaussians\[0\]\.height: Input should be greater than or equal to 0 \(got -3\)'
huge_value.json: 'vehicles\[0\]\.speed: Input should be less than or equal to 1000000000 \(got 1e\+300\)'
huge_value.yaml: 'vehicles\[0\]\.speed: Input should be less than or equal to 1000000000 \(got 1e\+300\)'
id_empty.json: "waypoints\\[0\\]\\.id: String should have at least 1 character \\(got ''\\)"
id_is_number.yaml: 'vehicles\[0\]\.id: Input should be a valid string \(got 7\)'
inf_speed.yaml: 'vehicles\[0\]\.speed: Input should be a finite number \(got inf\)'
int_too_long.yaml: 'invalid YAML value \(Exceeds the limit \(4300 digits\)'
json_infinity_literal.json: '-Infinity is not a finite number'
json_nan_literal.json: 'NaN is not a finite number'
keepout_collinear.json: 'keepouts\[0\]: area 0 is not above 1e-08 \(1e-12 x max\(size\)\^2\); the triangle is degenerate'
keepout_point_three_numbers.yaml: 'keepouts\[0\]\[0\]: takes at most 2 items \(got \[70, 70, 0\]\)'
keepout_sliver.json: 'keepouts\[0\]: area 5e-10 is not above 1e-08 .*degenerate'
keepout_two_points.yaml: 'keepouts\[0\]: needs more values \(got \[\[10, 10\], \[20, 20\]\]\)'
makespan_weight_negative.yaml: 'objective\.makespan_weight: Input should be greater than or equal to 0 \(got -1\)'
missing_cost.yaml: '\.yaml: cost: required field is missing'
missing_cost_base.json: 'cost\.base: required field is missing'
missing_relative_from.yaml: 'relative\[0\]\.from: required field is missing'
missing_size.yaml: '\.yaml: size: required field is missing'
missing_vehicle_id.yaml: 'vehicles\[1\]\.id: required field is missing'
missing_vehicles.json: '\.json: vehicles: required field is missing'
missing_waypoint_center.json: 'waypoints\[1\]\.center: required field is missing'
name_not_string.yaml: 'name: Input should be a valid string \(got 5\)'
nan_coordinate.yaml: 'waypoints\[0\]\.center\[0\]: Input should be a finite number \(got nan\)'
non_utf8.yaml: 'not UTF-8 text \(bad byte at offset 9\)'
python_tag.yaml: "invalid YAML \\(could not determine a constructor for the tag 'tag:yaml\\.org,2002:python/object/apply:os\\.system'\\)"
radius_negative.json: 'waypoints\[1\]\.radius: Input should be greater than or equal to 0 \(got -1\)'
recursive_alias.yaml: 'size\[1\]: Input should be a valid number \(got \[100, \[\.\.\.\]\]\)'
relative_from_equals_to.yaml: "relative\\[0\\]: from and to are both 'w1'; they must differ"
relative_min_above_max.json: 'relative\[0\]: min 2 is above max 1; need min <= max'
relative_unknown_waypoint.json: "relative\\[0\\]\\.to: 'w9' is not a waypoint id"
sigma_negative.yaml: 'cost\.gaussians\[0\]\.sigma\[1\]: Input should be greater than 0 \(got -5\)'
sigma_three_numbers.json: 'cost\.gaussians\[0\]\.sigma: takes at most 2 items \(got \[1, 2, 3\]\)'
sigma_zero.yaml: 'cost\.gaussians\[0\]\.sigma\[0\]: Input should be greater than 0 \(got 0\)'
size_negative.yaml: 'size\[0\]: Input should be greater than 0 \(got -100\)'
size_one_number.json: 'size: needs more values \(got \[100\]\)'
speed_negative.json: 'vehicles\[1\]\.speed: Input should be greater than 0 \(got -5\)'
speed_zero.yaml: 'vehicles\[0\]\.speed: Input should be greater than 0 \(got 0\)'
start_outside_map.yaml: 'vehicles\[1\]\.start: \[120\.0, 10\.0\] lies outside the map \[0, 100\] x \[0, 100\]'
string_for_number.yaml: "vehicles\\[0\\]\\.speed: Input should be a valid number \\(got 'fast'\\)"
top_level_list.json: 'expected a mapping at the top level, got list'
top_level_list.yaml: 'expected a mapping at the top level, got list'
truncated.json: 'line \d+ column \d+: invalid JSON \(Expecting value\)'
turn_radius_zero.yaml: 'vehicles\[1\]\.turn_radius: Input should be greater than 0 \(got 0\)'
unknown_key_relative.yaml: "relative\\[0\\]\\.minimum: unknown key \\(value 0\\.5\\); did you mean 'min'\\?"
unknown_key_top_level.yaml: "\\.yaml: keepout: unknown key \\(value \\[\\[\\[70, 70\\].*; did you mean 'keepouts'\\?$"
unknown_key_turn_raduis.yaml: "vehicles\\[0\\]\\.turn_raduis: unknown key \\(value 1\\.5\\); did you mean 'turn_radius'\\?"
unknown_key_units.yaml: "units\\.speed: unknown key \\(value 'mph'\\); the keys allowed here are distance, time$"
unknown_key_waypoint.json: "waypoints\\[1\\]\\.forbiden_vehicles: unknown key \\(value \\['uav2'\\]\\); did you mean 'forbidden_vehicles'\\?"
vehicle_not_mapping.json: "vehicles\\[0\\]: Input should be a valid dictionary.*\\(got 'uav1'\\)"
vehicles_empty.yaml: 'vehicles: needs at least 1 item \(got \[\]\)'
waypoint_center_outside_map.json: 'waypoints\[0\]\.center: \[50\.0, -1\.0\] lies outside the map \[0, 100\] x \[0, 100\]'
waypoints_not_list.json: "waypoints: must be a list \\(got \\{'w1'"
whitespace_only.json: 'empty file'
window_end_not_number.json: "waypoints\\[0\\]\\.window\\[1\\]: Input should be a valid number \\(got 'later'\\)"
window_start_after_end.yaml: 'waypoints\[0\]\.window: start 50 is after end 10'
window_start_null.yaml: 'waypoints\[0\]\.window\[0\]: Input should be a valid number \(got None\)'
yaml_bomb.yaml: 'aliases expand to more than 2000000 nodes \(a YAML bomb\?\); refused'
yaml_syntax_error.yaml: "line 3 column 9: invalid YAML \\((did not find )?expected ',' or '\\]'"
pin_unknown_vehicle.yaml: "waypoints\\[1\\]\\.vehicle: 'uav3' is not a vehicle id"
pin_forbidden_vehicle.yaml: "waypoints\\[1\\]\\.vehicle: 'uav2' is also in its forbidden_vehicles"
