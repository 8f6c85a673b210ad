function env = dipole_test_env()
%DIPOLE_TEST_ENV  The apps and the source tree the Octave tests use (ctest sets them:
%   matlab/CMakeLists.txt), and a fresh temporary folder.
env.csv = getenv('DIPOLE_CSV');
env.field = getenv('DIPOLE_FIELD');
env.track = getenv('DIPOLE_TRACK');
env.source = getenv('DIPOLE_SOURCE');
if isempty(env.csv) || isempty(env.field) || isempty(env.track) || isempty(env.source)
  error('dipole:test', 'DIPOLE_CSV, DIPOLE_FIELD, DIPOLE_TRACK and DIPOLE_SOURCE must be set');
end
env.tmp = tempname();
mkdir(env.tmp);
end
