% Loads the MAT export of the known recording with Octave's load and checks
% the variables against values Octave computes itself (record_known_values.py
% defines them), the MATLAB names, and the cadmus_info struct.
% usage: octave-cli --norc --no-gui -q record_check_mat.m MAT EVERY VERSION
% VERSION 7.3: Octave 7 reads MATLAB's HDF5 files only in part: texts come
% back as uint16 codes, an empty text as its size, and cells not at all; the
% checks it cannot pass there (the empty unit, event_text) are left out.
args = argv();
file = args{1};
every = str2double(args{2});
hdf5 = strcmp(args{3}, '7.3');
records = 5000;
k = (0:every:records - 1)';
s = load(file);
expected = sort({'time_s', 'ramp', 'bits', 'tiny', 'big', 'taps_0', 'taps_1', 'taps_2', ...
                 'end_', 'x2nd_order', 'time_s_2', 'cadmus_info'});
% Octave shows a 7.3 file's HDF5 reference group (#refs#, where cells keep
% their elements) as a variable __refs_; it is not one of the export's.
got = sort(fieldnames(s))';
got = got(!strncmp(got, '__', 2));
if !isequal(got, expected)
  error('record_check_mat: variables %s', strjoin(got, ' '));
end
check = @(name, want) assert(isequal(size(s.(name)), [numel(k), 1]) && ...
                             isa(s.(name), 'double') && isequal(s.(name), want), ...
                             'record_check_mat: %s differs', name);
check('time_s', k * 1e-3);
check('ramp', k * 0.25);
check('taps_0', (3 * k + 0) / 7);
check('taps_1', (3 * k + 1) / 7);
check('taps_2', (3 * k + 2) / 7);
check('end_', k .* (1 - 2 * mod(k, 2)));
check('x2nd_order', k * -1e-7);
check('time_s_2', k * 0.5);
fmax = double(realmax('single'));
big = [fmax; fmax + 2^103; fmax + 2^102; -1e300; 1e-50; 1 + 2^-24; 1 + 3 * 2^-24; 16777217; -0; 0.1];
check('big', big(mod(k, 10) + 1));
info = s.cadmus_info;
% Octave's reader of 7.3 (HDF5) files returns MATLAB's char arrays as their
% uint16 codes; char() gives the text back, and leaves a char as it is.
text = @(x) char(x(:)');
assert(strcmp(text(info.plant), 'export check'), 'record_check_mat: plant %s', text(info.plant));
assert(isa(info.seed, 'uint64') && info.seed == 20100901, 'record_check_mat: seed');
assert(info.step_s == 1e-3 && info.export_every == every, 'record_check_mat: step or every');
assert(strcmp(text(info.units.taps_1), 'rad') && strcmp(text(info.units.x2nd_order), '1/s') && ...
       strcmp(text(info.units.time_s), 's'), 'record_check_mat: units');
assert(hdf5 || (ischar(info.units.end_) && isempty(info.units.end_)), 'record_check_mat: empty unit');
assert(isequal(info.event_step, [10; 10; 2500; 4998]), 'record_check_mat: event_step');
assert(isequal(info.event_time_s, [10; 10; 2500; 4998] * 1e-3), 'record_check_mat: event_time_s');
if !hdf5
  texts = info.event_text;
  assert(iscell(texts) && isequal(texts, {'load step on'; 'set taps[2] = 0.5'; ...
                                          'sensor register 3: bias 0.25'; 'paused'}), ...
         'record_check_mat: event_text %s', strjoin(texts', ' | '));
end
printf('%s: %d variables of %d rows loaded by Octave %s\n', file, numel(got) - 1, numel(k), version());
