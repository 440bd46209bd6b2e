// Reading a STEP, IGES or BREP file into an OpenCASCADE shape, with the file's length unit.
#include <cctype>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <cmath>
#include <mutex>
#include <sstream>

#include <sys/wait.h>
#include <unistd.h>

#include <BRepTools.hxx>
#include <BRep_Builder.hxx>
#include <IGESControl_Reader.hxx>
#include <IGESData_GlobalSection.hxx>
#include <IGESData_IGESModel.hxx>
#include <Interface_Static.hxx>
#include <Message.hxx>
#include <Message_Messenger.hxx>
#include <STEPControl_Reader.hxx>
#include <Standard_Failure.hxx>
#include <TColStd_SequenceOfAsciiString.hxx>

#include "mesh/cad/brep_shape.h"
#include "mesh/mesh_error.h"

namespace isoquad::cad::detail {
namespace {

std::string lower(std::string s) {
  for (auto& c : s) c = char(std::tolower(static_cast<unsigned char>(c)));
  while (!s.empty() && (s.back() == ' ' || s.back() == '.')) s.pop_back();
  while (!s.empty() && (s.front() == ' ' || s.front() == '.')) s.erase(s.begin());
  return s;
}

// OpenCASCADE prints reader diagnostics through its default messenger on stdout, which would
// mix with isoquad's own output (JSON included): no printers. Errors reach us as statuses.
void silenceOnce() {
  static std::once_flag once;
  std::call_once(once, [] { Message::DefaultMessenger()->ChangePrinters().Clear(); });
}

// The reader's unit: OpenCASCADE converts every length it reads to "xstep.cascade.unit".
double cascadeUnitMm() {
  const char* u = Interface_Static::CVal("xstep.cascade.unit");
  double mm = u ? millimetresPer(u) : 0;
  return mm > 0 ? mm : 1;
}

LoadedShape readStep(const std::string& name, const std::string& bytes) {
  STEPControl_Reader reader;
  std::istringstream in(bytes);
  if (reader.ReadStream(name.c_str(), in) != IFSelect_RetDone)
    throw MeshError(name, "OpenCASCADE cannot read the file as STEP (not a STEP file, or malformed)");
  LoadedShape out;
  out.format = "step";
  TColStd_SequenceOfAsciiString lengths, angles, solid_angles;
  reader.FileUnits(lengths, angles, solid_angles);
  if (lengths.Length() > 0) {
    out.file_unit = lower(lengths.First().ToCString());
    for (int k = 2; k <= lengths.Length(); ++k)
      if (lower(lengths.Value(k).ToCString()) != out.file_unit)
        throw MeshError(name, "the file uses several length units (" + out.file_unit + ", " +
                                  lower(lengths.Value(k).ToCString()) + ")");
    out.file_unit_mm = millimetresPer(out.file_unit);
  }
  out.reader_unit_mm = cascadeUnitMm();
  if (reader.TransferRoots() == 0) throw MeshError(name, "the STEP file holds no shape OpenCASCADE can transfer");
  out.shape = reader.OneShape();
  return out;
}

// IGES global section unit flags (IGES 5.3, section 2.2.4.3, parameter 14).
double igesFlagMm(int flag) {
  switch (flag) {
    case 1: return 25.4;
    case 2: return 1;
    case 4: return 304.8;
    case 5: return 1609344;
    case 6: return 1000;
    case 7: return 1e6;
    case 8: return 0.0254;
    case 9: return 1e-3;
    case 10: return 10;
    case 11: return 2.54e-5;
    default: return 0;
  }
}

LoadedShape readIges(const std::string& name, const std::string& bytes) {
  IGESControl_Reader reader;
  // OpenCASCADE 7.6 reads IGES from files only (its IGES work library has no stream reader:
  // ReadStream always fails), so the bytes go through a temporary file.
  const char* dir = std::getenv("TMPDIR");
  std::string tmp = std::string(dir && *dir ? dir : "/tmp") + "/isoquad-iges-XXXXXX";
  const int fd = mkstemp(tmp.data());
  if (fd < 0) throw MeshError(name, std::string("cannot make a temporary file to read the IGES from: ") + std::strerror(errno));
  const bool written = ::write(fd, bytes.data(), bytes.size()) == ssize_t(bytes.size());
  ::close(fd);
  const IFSelect_ReturnStatus status = written ? reader.ReadFile(tmp.c_str()) : IFSelect_RetFail;
  std::remove(tmp.c_str());
  if (!written) throw MeshError(name, "cannot write the temporary file to read the IGES from (" + tmp + ")");
  if (status != IFSelect_RetDone)
    throw MeshError(name, "OpenCASCADE cannot read the file as IGES (not an IGES file, or malformed)");
  LoadedShape out;
  out.format = "iges";
  Handle(IGESData_IGESModel) model = reader.IGESModel();
  if (!model.IsNull()) {
    const IGESData_GlobalSection& g = model->GlobalSection();
    Handle(TCollection_HAsciiString) unit = g.UnitName();
    out.file_unit = unit.IsNull() ? "" : lower(unit->ToCString());
    out.file_unit_mm = igesFlagMm(g.UnitFlag());
    if (out.file_unit_mm == 0) out.file_unit_mm = millimetresPer(out.file_unit);
  }
  out.reader_unit_mm = cascadeUnitMm();
  if (reader.TransferRoots() == 0) throw MeshError(name, "the IGES file holds no shape OpenCASCADE can transfer");
  out.shape = reader.OneShape();
  return out;
}

LoadedShape readBrep(const std::string& name, const std::string& bytes) {
  LoadedShape out;
  out.format = "brep";
  std::istringstream in(bytes);
  BRep_Builder builder;
  BRepTools::Read(out.shape, in, builder);
  if (out.shape.IsNull()) throw MeshError(name, "OpenCASCADE cannot read the file as BREP (not a BREP file, or malformed)");
  return out;  // a BREP file states no unit: coordinates are taken as they are
}

std::string extensionOf(const std::string& name) {
  auto dot = name.find_last_of('.'), slash = name.find_last_of('/');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) return "";
  return lower(name.substr(dot + 1));
}

}  // namespace

double millimetresPer(const std::string& unit) {
  const std::string u = lower(unit);
  struct Named { const char* name; double mm; };
  static const Named known[] = {
      {"mm", 1},          {"millimetre", 1},   {"millimeter", 1},  {"m", 1000},      {"metre", 1000},
      {"meter", 1000},    {"cm", 10},          {"centimetre", 10}, {"centimeter", 10}, {"in", 25.4},
      {"inch", 25.4},     {"inches", 25.4},    {"ft", 304.8},      {"foot", 304.8},  {"feet", 304.8},
      {"um", 1e-3},       {"micron", 1e-3},    {"micrometre", 1e-3}, {"micrometer", 1e-3},
      {"km", 1e6},        {"kilometre", 1e6},  {"kilometer", 1e6}, {"mil", 0.0254},  {"mi", 1609344},
      {"mile", 1609344},  {"uin", 2.54e-5},    {"microinch", 2.54e-5}};
  for (const Named& k : known)
    if (u == k.name) return k.mm;
  return 0;
}

std::string unitName(double mm) {
  struct Named { const char* name; double mm; };
  static const Named shortest[] = {{"mm", 1}, {"m", 1000}, {"in", 25.4}, {"cm", 10}, {"ft", 304.8}, {"um", 1e-3}, {"km", 1e6}};
  for (const Named& k : shortest)
    if (mm > 0 && std::abs(mm / k.mm - 1) < 1e-12) return k.name;
  return "";
}

namespace {

LoadedShape readAny(const std::string& name, const std::string& ext, const std::string& bytes) {
  try {
    LoadedShape s;
    if (ext == "step" || ext == "stp") s = readStep(name, bytes);
    else if (ext == "iges" || ext == "igs") s = readIges(name, bytes);
    else if (ext == "brep") s = readBrep(name, bytes);
    else throw MeshError(name, "not a CAD file extension ('." + ext + "')");
    if (s.shape.IsNull()) throw MeshError(name, "the file holds no shape");
    return s;
  } catch (const Standard_Failure& e) {
    throw MeshError(name, std::string("OpenCASCADE failed reading the file: ") + e.GetMessageString());
  }
}

// OpenCASCADE's readers can crash on a malformed file (a fuzzed STEP file makes 7.6's
// TransferRoots dereference a null entity), and a crash there would take the whole build down
// with it. The file is read once in a child process first: a child that dies of a signal makes
// a named error; one that exits (read or refused) lets the read below run in this process,
// which then gives the shape or the reader's own message. The child runs only the reader, on
// one thread, under the translators' lock (no other thread is in the translators), and leaves
// by _exit (no destructors, no buffered output). Where fork fails the file is read in-process.
void probeInChild(const std::string& name, const std::string& ext, const std::string& bytes) {
  std::fflush(nullptr);
  const pid_t pid = fork();
  if (pid < 0) return;
  if (pid == 0) {
    try {
      readAny(name, ext, bytes);
    } catch (...) {
    }
    _exit(0);
  }
  int status = 0;
  while (waitpid(pid, &status, 0) < 0)
    if (errno != EINTR) return;
  // The child leaves by _exit(0) on every path it controls; anything else is a crash (a
  // sanitizer runtime, for one, reports a fault and exits non-zero instead of dying of it).
  const bool crashed = WIFSIGNALED(status) || (WIFEXITED(status) && WEXITSTATUS(status) != 0);
  if (crashed)
    throw MeshError(name, std::string("OpenCASCADE's reader crashed on this file (") +
                              (WIFSIGNALED(status) ? strsignal(WTERMSIG(status)) : "exit " + std::to_string(WEXITSTATUS(status))) +
                              "): it is malformed or uses a construct the reader cannot handle");
}

}  // namespace

LoadedShape loadShape(const std::string& name, const std::string& bytes) {
  silenceOnce();
  const std::string ext = extensionOf(name);
  // The STEP and IGES translators keep their parameters (Interface_Static) and models in
  // process-wide state: one file at a time (reading is a small part of an instance's time).
  static std::mutex translators;
  std::lock_guard<std::mutex> lock(translators);
  probeInChild(name, ext, bytes);
  return readAny(name, ext, bytes);
}

}  // namespace isoquad::cad::detail
