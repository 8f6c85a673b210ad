function out = run_app(command)
%RUN_APP  Runs an app's command line; its standard output, or an error with its status.
[status, out] = system(command);
if status ~= 0
  error('dipole:test', 'command failed (exit %d): %s\n%s', status, command, out);
end
end
