/* Writes a test FMU's modelDescription.xml (FMI 2.0 section 2.2 or FMI 3.0
 * section 2.4) from its model table: describe VERSION OUT.xml [DEFECT].
 * DEFECT makes one of the malformed-FMU corpus: version (fmiVersion 1.5),
 * undeclared-vr (ModelStructure names a variable that does not exist),
 * string and string-input (a String parameter, a String input), int64
 * (FMI 3: an Enumeration parameter and an Int64 output past the table),
 * narrow (FMI 3: Float32 and the small integer types past the table),
 * start-range (a start value outside its min/max), clock (an FMI 3 clock),
 * array (an FMI 3 array). */
#include <stdio.h>
#include <string.h>

#include "models/test_model.h"

/* The model's functions are linked in but never run here. */
void model_log(Model* m, int error, const char* message) { (void)m, (void)error, (void)message; }

static const char* causality(const VarDef* v) {
  static const char* const n[] = {"parameter", "input", "output", "local", "independent"};
  return n[v->causality];
}
static const char* variability(const VarDef* v) {
  static const char* const n[] = {"constant", "fixed", "tunable", "discrete", "continuous"};
  return n[v->variability];
}
static int derivative_of(int state) {
  for (int i = 0; i < N_VARS; ++i) {
    if (VARS[i].derivative_of == state) return i;
  }
  return -1;
}
static int needs_initial_exact(const VarDef* v) {
  return v->has_start && (v->causality == C_LOCAL || v->causality == C_OUTPUT);
}

static void range(const VarDef* v, int start_defect) {
  if (v->unit && *v->unit) printf(" unit=\"%s\"", v->unit);
  if (v->min <= v->max && v->type != T_BOOL) printf(" min=\"%.17g\" max=\"%.17g\"", v->min, v->max);
  if (v->has_start) {
    double s = v->start;
    if (start_defect && v->min <= v->max) s = v->max + 1.0;
    if (v->type == T_BOOL) printf(" start=\"%s\"", s != 0.0 ? "true" : "false");
    else printf(" start=\"%.17g\"", s);
  }
}

/* DefaultExperiment; the "start-time" variant starts the FMU's clock at 0.6 s. */
static void default_experiment(const char* defect) {
  printf("  <DefaultExperiment startTime=\"%s\" stepSize=\"%.17g\"/>\n", strcmp(defect, "start-time") == 0 ? "0.6" : "0",
         DEFAULT_STEP);
}

static void fmi2(const char* defect) {
  printf("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n");
  printf("<fmiModelDescription fmiVersion=\"%s\" modelName=\"%s\" guid=\"%s\" numberOfEventIndicators=\"%d\">\n",
         strcmp(defect, "version") == 0 ? "1.5" : "2.0", MODEL_NAME, MODEL_TOKEN, N_INDICATORS);
  if (HAS_ME) printf("  <ModelExchange modelIdentifier=\"%s\"/>\n", MODEL_NAME);
  if (HAS_CS) printf("  <CoSimulation modelIdentifier=\"%s\"/>\n", MODEL_NAME);
  default_experiment(defect);
  printf("  <ModelVariables>\n");
  int start_defect_done = 0;
  for (int i = 0; i < N_VARS; ++i) {
    const VarDef* v = &VARS[i];
    printf("    <ScalarVariable name=\"%s\" valueReference=\"%d\" causality=\"%s\" variability=\"%s\"%s>\n", v->name, i,
           causality(v), variability(v), needs_initial_exact(v) && v->variability != V_CONSTANT ? " initial=\"exact\"" : "");
    static const char* const t[] = {"Real", "Integer", "Boolean"};
    printf("      <%s", t[v->type]);
    const int defect_here = strcmp(defect, "start-range") == 0 && !start_defect_done && v->min <= v->max && v->has_start;
    start_defect_done |= defect_here;
    range(v, defect_here);
    if (v->derivative_of >= 0) printf(" derivative=\"%d\"", v->derivative_of + 1);
    printf("/>\n    </ScalarVariable>\n");
  }
  if (strncmp(defect, "string", 6) == 0) {
    printf("    <ScalarVariable name=\"label\" valueReference=\"%d\" causality=\"%s\" variability=\"%s\">\n"
           "      <String start=\"hello\"/>\n    </ScalarVariable>\n",
           N_VARS, strcmp(defect, "string-input") == 0 ? "input" : "parameter",
           strcmp(defect, "string-input") == 0 ? "discrete" : "fixed");
  }
  printf("  </ModelVariables>\n  <ModelStructure>\n    <Outputs>\n");
  for (int i = 0; i < N_VARS; ++i) {
    if (VARS[i].causality == C_OUTPUT) printf("      <Unknown index=\"%d\"/>\n", i + 1);
  }
  if (strcmp(defect, "undeclared-vr") == 0) printf("      <Unknown index=\"%d\"/>\n", N_VARS + 7);
  printf("    </Outputs>\n");
  if (N_STATES) {
    printf("    <Derivatives>\n");
    for (int s = 0; s < N_STATES; ++s) printf("      <Unknown index=\"%d\"/>\n", derivative_of(STATES[s]) + 1);
    printf("    </Derivatives>\n");
  }
  printf("  </ModelStructure>\n</fmiModelDescription>\n");
}

/* The "narrow" variant (FMI 3): past the table, a tunable parameter and an
 * output of each of Float32, Int8, UInt8, Int16, UInt16, UInt32 and UInt64,
 * at references N_VARS + 2 + 2 i and N_VARS + 3 + 2 i; the model copies each
 * parameter to its output. The starts reach toward each type's limits. */
static void narrow_variables(void) {
  static const char* const types[] = {"Float32", "Int8", "UInt8", "Int16", "UInt16", "UInt32", "UInt64"};
  static const char* const names[] = {"f32", "i8", "u8", "i16", "u16", "u32", "u64"};
  static const char* const starts[] = {"0.1", "-100", "200", "-30000", "60000", "4000000000", "9007199254740992"};
  for (int i = 0; i < 7; ++i) {
    printf("    <%s name=\"%s\" valueReference=\"%d\" causality=\"parameter\" variability=\"tunable\" start=\"%s\"/>\n",
           types[i], names[i], N_VARS + 2 + 2 * i, starts[i]);
    printf("    <%s name=\"%s_out\" valueReference=\"%d\" causality=\"output\" variability=\"discrete\"/>\n", types[i],
           names[i], N_VARS + 3 + 2 * i);
  }
}

static void fmi3(const char* defect) {
  printf("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n");
  printf("<fmiModelDescription fmiVersion=\"%s\" modelName=\"%s\" instantiationToken=\"%s\">\n",
         strcmp(defect, "version") == 0 ? "1.5" : "3.0", MODEL_NAME, MODEL_TOKEN);
  if (HAS_ME) printf("  <ModelExchange modelIdentifier=\"%s\"/>\n", MODEL_NAME);
  if (HAS_CS) printf("  <CoSimulation modelIdentifier=\"%s\"/>\n", MODEL_NAME);
  if (strcmp(defect, "int64") == 0) {
    printf("  <TypeDefinitions>\n    <EnumerationType name=\"Mode\">\n      <Item name=\"slow\" value=\"1\"/>\n"
           "      <Item name=\"fast\" value=\"2\"/>\n    </EnumerationType>\n  </TypeDefinitions>\n");
  }
  default_experiment(defect);
  printf("  <ModelVariables>\n");
  int start_defect_done = 0;
  for (int i = 0; i < N_VARS; ++i) {
    const VarDef* v = &VARS[i];
    static const char* const t[] = {"Float64", "Int32", "Boolean"};
    printf("    <%s name=\"%s\" valueReference=\"%d\" causality=\"%s\" variability=\"%s\"%s", t[v->type], v->name, i,
           causality(v), variability(v), needs_initial_exact(v) && v->variability != V_CONSTANT ? " initial=\"exact\"" : "");
    const int defect_here = strcmp(defect, "start-range") == 0 && !start_defect_done && v->min <= v->max && v->has_start;
    start_defect_done |= defect_here;
    range(v, defect_here);
    if (v->derivative_of >= 0) printf(" derivative=\"%d\"", v->derivative_of);
    printf("/>\n");
  }
  if (strncmp(defect, "string", 6) == 0) {
    printf("    <String name=\"label\" valueReference=\"%d\" causality=\"%s\" variability=\"%s\">"
           "<Start value=\"hello\"/></String>\n",
           N_VARS, strcmp(defect, "string-input") == 0 ? "input" : "parameter",
           strcmp(defect, "string-input") == 0 ? "discrete" : "fixed");
  }
  if (strcmp(defect, "int64") == 0) {
    printf("    <Enumeration name=\"mode\" valueReference=\"%d\" causality=\"parameter\" variability=\"tunable\" "
           "declaredType=\"Mode\" start=\"2\"/>\n", N_VARS);
    printf("    <Int64 name=\"mode_out\" valueReference=\"%d\" causality=\"output\" variability=\"discrete\"/>\n",
           N_VARS + 1);
  }
  if (strcmp(defect, "narrow") == 0) narrow_variables();
  if (strcmp(defect, "clock") == 0) printf("    <Clock name=\"tick\" valueReference=\"%d\" causality=\"input\"/>\n", N_VARS);
  if (strcmp(defect, "array") == 0) {
    printf("    <Float64 name=\"taps\" valueReference=\"%d\" causality=\"parameter\" variability=\"fixed\" start=\"0 0\">\n"
           "      <Dimension start=\"2\"/>\n    </Float64>\n", N_VARS);
  }
  printf("  </ModelVariables>\n  <ModelStructure>\n");
  for (int i = 0; i < N_VARS; ++i) {
    if (VARS[i].causality == C_OUTPUT) printf("    <Output valueReference=\"%d\"/>\n", i);
  }
  if (strcmp(defect, "undeclared-vr") == 0) printf("    <Output valueReference=\"%d\"/>\n", N_VARS + 7);
  for (int s = 0; s < N_STATES; ++s) printf("    <ContinuousStateDerivative valueReference=\"%d\"/>\n", derivative_of(STATES[s]));
  for (int z = 0; z < N_INDICATORS; ++z) printf("    <EventIndicator valueReference=\"%d\"/>\n", INDICATOR_VARS[z]);
  printf("  </ModelStructure>\n</fmiModelDescription>\n");
}

int main(int argc, char** argv) {
  if (argc < 3) {
    fprintf(stderr, "usage: describe 2|3 OUT.xml [defect]\n");
    return 2;
  }
  if (!freopen(argv[2], "w", stdout)) {
    perror(argv[2]);
    return 1;
  }
  const char* defect = argc > 3 ? argv[3] : "";
  if (argv[1][0] == '2') fmi2(defect);
  else fmi3(defect);
  return 0;
}
