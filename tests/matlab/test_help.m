function test_help()
%TEST_HELP  `help NAME` shows each function's help text (its .m file beside the MEX file), and
%   the name calls the MEX file, not the help-only .m file.
for name = {'dipole_orbit_field', 'dipole_field', 'dipole_track'}
  text = evalc(['help ' name{1}]);
  if isempty(strfind(text, [upper(name{1}) '  '])) || isempty(strfind(text, 'Errors (identifiers)'))
    error('dipole:test', 'help %s: no help text:\n%s', name{1}, text);
  end
  where = which(name{1});
  if isempty(regexp(where, '\.mex$', 'once'))
    error('dipole:test', '%s resolves to %s, not its MEX file', name{1}, where);
  end
end
disp('test_help: passed');
end
