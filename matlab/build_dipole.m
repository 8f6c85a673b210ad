function build_dipole(eigen_include)
%BUILD_DIPOLE  Builds the dipole MEX files inside MATLAB or Octave, into this folder.
%   BUILD_DIPOLE() compiles dipole_orbit_field, dipole_field and dipole_track from the
%   sources beside this file (the library's headers in ../include and ../io/include, the io
%   layer's sources in ../io/src, compiled into each MEX file), with Eigen from
%   /usr/include/eigen3, pugixml and nlohmann/json from the system.
%   BUILD_DIPOLE(eigen_include) takes Eigen's include folder. Afterwards addpath this folder.
%   A CMake build does the same (the dipole_mex target, into <build>/matlab).
%
%   Needs a C++17 compiler: Octave's mkoctfile (Debian: octave-dev), or MATLAB's mex with a
%   supported compiler; Eigen >= 3.4, libpugixml-dev, nlohmann-json3-dev.
if nargin < 1
  eigen_include = '/usr/include/eigen3';
end
here = fileparts(mfilename('fullpath'));
root = fileparts(here);
incs = {['-I' fullfile(root, 'include')], ['-I' fullfile(root, 'io', 'include')], ...
        ['-I' here], ['-I' eigen_include]};
% The io layer's compiled part (dipole::io's static library in a CMake build).
io_files = dir(fullfile(root, 'io', 'src', '*.cpp'));
io_srcs = cellfun(@(f) fullfile(root, 'io', 'src', f), {io_files.name}, 'UniformOutput', false);
names = {'dipole_orbit_field', 'dipole_field', 'dipole_track'};
is_octave = exist('OCTAVE_VERSION', 'builtin') ~= 0;
old_flags = getenv('CXXFLAGS');  % restored at the end: the session's own setting
for k = 1:numel(names)
  src = fullfile(here, [names{k} '.cpp']);
  libs = {'-lpugixml'};  % the GP reader's OMM XML (io/src/omm_xml.cpp)
  fprintf('building %s\n', names{k});
  if is_octave
    setenv('CXXFLAGS', '-O2 -DNDEBUG -std=c++17');
    mkoctfile('--mex', incs{:}, src, io_srcs{:}, libs{:}, '-o', fullfile(here, [names{k} '.mex']));
  else
    mex('-largeArrayDims', 'CXXFLAGS=$CXXFLAGS -std=c++17', '-DNDEBUG', incs{:}, src, io_srcs{:}, libs{:}, ...
        '-outdir', here, '-output', names{k});
  end
end
if is_octave
  setenv('CXXFLAGS', old_flags);
end
end
