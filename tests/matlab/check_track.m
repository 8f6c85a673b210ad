function check_track(T, env, flags, what)
%CHECK_TRACK  The columns T of dipole_track against dipole-track with `flags`: every value
%   bit for bit (its .npy output), the utc text as its CSV writes it, the same column names.
npy = fullfile(env.tmp, 'track.npy');
csv = fullfile(env.tmp, 'track.csv');
run_app(sprintf('"%s" %s --format npy -o "%s"', env.track, flags, npy));
run_app(sprintf('"%s" %s -o "%s"', env.track, flags, csv));
app = read_npy_records(npy);
names = fieldnames(app);
if ~isequal(fieldnames(T), names)
  error('dipole:test', '%s: columns %s, the app''s %s', what, strjoin(fieldnames(T)', ','), ...
        strjoin(names', ','));
end
for k = 2:numel(names)
  assert_same_bits(T.(names{k}), app.(names{k}), [what ': ' names{k}]);
end
lines = strsplit(strtrim(fileread(csv)), "\n");
utc = cellfun(@(l) l(1:find(l == ',', 1) - 1), lines(2:end)', 'UniformOutput', false);
if ~isequal(T.utc, utc)
  error('dipole:test', '%s: the utc column differs from the app''s', what);
end
end
