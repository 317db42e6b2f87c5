# Writes tests/error-model/shaders/ and expected.tsv: each case is a correct shader of source/ with the
# mistake written into it (exact text substitutions), and the line its pointer must be on found by a marker
# text. Run it after changing a case: python3 tests/error-model/source/generate.py
import os, sys
here = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
bases = {c: open(os.path.join(here, 'source', f)).read() for c, f in (('a', 'skeleton.vert'), ('b', 'newer-skeleton.vert'), ('d', 'inline-main.vert'), ('e', 'locals-spanish.vert'), ('p', 'pseudocode.vert'))}
# (file name, base, [(old, new)], expected, line marker (a text on the mistaken line) or None, what)
A_LAMB = "        colRes = colRes + colFocus * matdiff * dot(L, NormSCO);"
A_SPEC = "    return colRes + matspec * colFocus * shine;"
A_SHINE = "    float shine = pow(dot(R, V), matshin);"
A_AMB = "    vec3 colRes = llumAmbient * matamb;"
B_DIF = "      colRes = colFocus * matdiff * dot (L, NormSCO);"
B_SPEC = "    return (matspec * colFocus * shine);"
B_SHINE = "    float shine = pow(max(0.0, dot(R, V)), matshin);"
B_AMB = "    return llumAmbient * matamb;"
D_AMB = "    fcolor = llumAmbient * matamb;"
D_DIF = "        fcolor += colFocus * matdiff * NdotL;"
P_AMB = "    vec3 c = Ia * matamb;"
P_DIF = "        c += If * matdiff * NL;"
P_SPEC = "            c += If * matspec * pow(RV, matshin);"
E_AMB = "    vec3 ambiente = luzAmbiente * matamb;"
E_DIF = "    vec3 colorDifuso = colorFoco * matdiff * difuso;"
E_SPEC = "    vec3 colorEspecular = colorFoco * matspec * especular;"
E_POW = "        especular = pow(max(dot(r, v), 0.0), matshin);"
D_SPEC = "            fcolor += matspec * colFocus * pow(RdotV, matshin);"
cases = [
 ("specular-matamb-skeleton", 'a', [(A_SPEC, A_SPEC.replace("matspec", "matamb"))], "specular-uses-matamb", "matamb * colFocus * shine", "matamb in the specular term"),
 ("specular-matamb-newer-skeleton", 'b', [(B_SPEC, B_SPEC.replace("matspec", "matamb"))], "specular-uses-matamb", "matamb * colFocus * shine", "matamb in the specular term"),
 ("specular-matamb-inline", 'd', [(D_SPEC, D_SPEC.replace("matspec", "matamb"))], "specular-uses-matamb", "matamb * colFocus * pow", "matamb in the specular term"),
 ("ambient-matdiff-skeleton", 'a', [(A_AMB, A_AMB.replace("matamb", "matdiff"))], "ambient-uses-matdiff", "llumAmbient * matdiff", "matdiff in the ambient term"),
 ("ambient-matdiff-inline", 'd', [(D_AMB, D_AMB.replace("matamb", "matdiff"))], "ambient-uses-matdiff", "llumAmbient * matdiff", "matdiff in the ambient term"),
 ("diffuse-matspec-newer-skeleton", 'b', [(B_DIF, B_DIF.replace("matdiff", "matspec"))], "diffuse-uses-matspec", "colFocus * matspec * dot", "matspec in the diffuse term"),
 ("diffuse-matamb-inline", 'd', [(D_DIF, D_DIF.replace("matdiff", "matamb"))], "diffuse-uses-matamb", "colFocus * matamb * NdotL", "matamb in the diffuse term"),
 ("ambient-no-material-newer-skeleton", 'b', [(B_AMB, "    return llumAmbient;")], "ambient-without-material", "return llumAmbient;", "the ambient term without matamb"),
 ("diffuse-no-material-skeleton", 'a', [(A_LAMB, A_LAMB.replace(" * matdiff", ""))], "diffuse-without-material", "colRes + colFocus * dot", "the diffuse term without matdiff"),
 ("specular-no-material-inline", 'd', [(D_SPEC, D_SPEC.replace("matspec * ", ""))], "specular-without-material", "fcolor += colFocus * pow", "the specular term without matspec"),
 ("diffuse-no-light-colour-skeleton", 'a', [(A_LAMB, A_LAMB.replace("colFocus * ", ""))], "diffuse-without-light-colour", "colRes + matdiff * dot", "the diffuse term without colFocus"),
 ("diffuse-no-light-colour-newer-skeleton", 'b', [(B_DIF, B_DIF.replace("colFocus * ", ""))], "diffuse-without-light-colour", "colRes = matdiff * dot", "the diffuse term without the light colour"),
 ("specular-no-light-colour-newer-skeleton", 'b', [(B_SPEC, B_SPEC.replace(" * colFocus", ""))], "specular-without-light-colour", "return (matspec * shine)", "the specular term without the light colour"),
 ("ambient-times-light-colour-inline", 'd', [(D_AMB, "    fcolor = llumAmbient * colFocus * matamb;")], "ambient-times-light-colour", "llumAmbient * colFocus * matamb", "the ambient term also times colFocus"),
 ("ambient-uses-light-colour-skeleton", 'a', [(A_AMB, "    vec3 colRes = colFocus * matamb;")], "ambient-uses-light-colour", "colFocus * matamb;", "colFocus where llumAmbient belongs"),
 ("diffuse-uses-ambient-light-newer-skeleton", 'b', [("vec3 Difus (vec3 NormSCO, vec3 L, vec3 colFocus)", "vec3 Difus (vec3 NormSCO, vec3 L, vec3 colFocus)"), (B_DIF, B_DIF.replace("colFocus", "llumAmbient"))], "diffuse-uses-ambient-light", "llumAmbient * matdiff * dot", "llumAmbient in the diffuse term"),
 ("specular-uses-ambient-light-inline", 'd', [(D_SPEC, D_SPEC.replace("colFocus", "llumAmbient"))], "specular-uses-ambient-light", "matspec * llumAmbient * pow", "llumAmbient in the specular term"),
 ("specular-assigned-inline", 'd', [(D_SPEC, "            fcolor = matspec * colFocus * pow(RdotV, matshin);")], "specular-replaces-lit-colour", "fcolor = matspec * colFocus * pow", "= where += was meant for the specular term"),
 ("phong-returns-specular-only-skeleton", 'a', [(A_SPEC, "    return matspec * colFocus * shine;")], "specular-replaces-colour", None, "Phong() returns the specular term alone (a return, not an assignment to the colour: no line)"),
 ("diffuse-assigned-skeleton", 'a', [(A_LAMB, "        colRes = colFocus * matdiff * dot(L, NormSCO);")], "diffuse-replaces-ambient", "colRes = colFocus * matdiff * dot", "= where += was meant for the diffuse term"),
 ("every-term-assigned-inline", 'd', [(D_DIF, "        fcolor = colFocus * matdiff * NdotL;"), (D_SPEC, "            fcolor = matspec * colFocus * pow(RdotV, matshin);")], "diffuse-replaces-ambient+specular-replaces-lit-colour", "fcolor = matspec * colFocus * pow", "every term assigned with ="),
 ("every-term-assigned-no-shininess-check-inline", 'd', [(D_DIF, "        fcolor = colFocus * matdiff * NdotL;"), (D_SPEC, "            fcolor = matspec * colFocus * pow(RdotV, matshin);"), ("        if (matshin > 0.0)\n", "")], "no-shininess-zero-check+only-specular-term|no-shininess-zero-check+specular-replaces-lit-colour", "fcolor = matspec * colFocus * pow", "every term assigned with =, no shininess check"),
 ("ambient-twice-skeleton", 'a', [("    fcolor = Phong(NormSCO, L, vertexSCO);", "    fcolor = llumAmbient * matamb + Phong(NormSCO, L, vertexSCO);")], "ambient-twice", "fcolor = llumAmbient * matamb + Phong", "the ambient term added again in Phong()"),
 ("early-return-black-skeleton", 'a', [("    if (dot(NormSCO, L) < 0)\n        return colRes;", "    if (dot(NormSCO, L) < 0)\n        return vec3(0.0);")], "back-faces-black", "return vec3(0.0);", "return black where dot(N, L) < 0"),
 ("specular-no-ndotl-check-skeleton", 'a', [("    if (dot(NormSCO, L) < 0)\n        return colRes;\n", "")], "specular-without-n-dot-l-check", None, "the specular term without its dot(N, L) check (a line left out)"),
 ("specular-no-ndotl-check-newer-skeleton", 'b', [("    if ((dot(NormSCO,L) < 0) || (matshin == 0))", "    if (matshin == 0)")], "specular-without-n-dot-l-check", None, "the specular term's condition lost dot(N, L) < 0"),
 ("specular-times-ndotl-inline", 'd', [(D_SPEC, "            fcolor += matspec * colFocus * pow(RdotV, matshin) * NdotL;")], "specular-times-n-dot-l", "pow(RdotV, matshin) * NdotL", "the specular term times dot(N, L)"),
 ("pow-swapped-skeleton", 'a', [(A_SHINE, "    float shine = pow(matshin, dot(R, V));")], "pow-arguments-swapped", "pow(matshin, dot(R, V))", "pow(matshin, dot(R, V))"),
 ("pow-swapped-newer-skeleton", 'b', [(B_SHINE, "    float shine = pow(matshin, max(0.0, dot(R, V)));")], "pow-arguments-swapped", "pow(matshin, max", "pow(matshin, ...)"),
 ("exponent-doubled-inline", 'd', [(D_SPEC, D_SPEC.replace("pow(RdotV, matshin)", "pow(RdotV, 2.0 * matshin)"))], "exponent-doubled", "2.0 * matshin", "the exponent doubled"),
 ("exponent-halved-newer-skeleton", 'b', [(B_SHINE, "    float shine = pow(max(0.0, dot(R, V)), matshin / 2.0);")], "exponent-halved", "matshin / 2.0", "the exponent halved"),
 ("no-pow-skeleton", 'a', [(A_SHINE, "    float shine = dot(R, V);")], "exponent-ignored", None, "dot(R, V) with no pow"),
 ("diffuse-abs-skeleton", 'a', [("    if (dot(L, NormSCO) > 0)\n" + A_LAMB, "    colRes = colRes + colFocus * matdiff * abs(dot(L, NormSCO));")], "diffuse-abs", "abs(dot(L, NormSCO))", "abs(dot(N, L)) with no condition"),
 ("specular-abs-inline", 'd', [("        float RdotV = max(dot(R, V), 0.0);", "        float RdotV = abs(dot(R, V));")], "specular-abs", "abs(dot(R, V))", "abs(dot(R, V))"),
 ("diffuse-condition-inverted-skeleton", 'a', [("    if (dot(L, NormSCO) > 0)", "    if (dot(L, NormSCO) < 0)")], "diffuse-condition-inverted", "if (dot(L, NormSCO) < 0)", "if (dot(N, L) < 0) around the diffuse term"),
 ("normal-matrix-inverse-only-skeleton", 'a', [("    mat3 NormalMatrix = inverse(transpose(mat3(view * TG)));", "    mat3 NormalMatrix = inverse(mat3(view * TG));")], "normal-matrix-inverse-only|normal-row-vector", "inverse(mat3(view * TG))", "inverse without transpose"),
 ("normal-matrix-inverse-only-inline", 'd', [("    mat3 NM = inverse(transpose(mat3(view * TG)));", "    mat3 NM = inverse(mat3(view * TG));")], "normal-matrix-inverse-only|normal-row-vector", "inverse(mat3(view * TG))", "inverse without transpose"),
 ("normal-matrix-transpose-only-newer-skeleton", 'b', [("    vec3 NormSCO = normalize (inverse (transpose (mat3 (view * TG))) * normal);", "    vec3 NormSCO = normalize (transpose (mat3 (view * TG)) * normal);")], "normal-matrix-transpose-only", "transpose (mat3 (view * TG))", "transpose without inverse"),
 ("normal-matrix-view-only-inline", 'd', [("    mat3 NM = inverse(transpose(mat3(view * TG)));", "    mat3 NM = inverse(transpose(mat3(view)));")], "normal-matrix-from-view-only", "mat3(view)))", "the normal matrix of view alone"),
 ("normal-matrix-mat3-tg-skeleton", 'a', [("    mat3 NormalMatrix = inverse(transpose(mat3(view * TG)));", "    mat3 NormalMatrix = mat3(TG);")], "normal-matrix-mat3-tg", "mat3(TG);", "mat3(TG) as the normal matrix"),
 ("normal-times-matrix-newer-skeleton", 'b', [("    vec3 NormSCO = normalize (inverse (transpose (mat3 (view * TG))) * normal);", "    vec3 NormSCO = normalize (normal * inverse (transpose (mat3 (view * TG))));")], "normal-row-vector|normal-matrix-inverse-only", "normalize (normal * inverse", "normal * NormalMatrix"),
 ("normal-reversed-inline", 'd', [("    vec3 N = normalize(NM * normal);", "    vec3 N = -normalize(NM * normal);")], "normal-reversed", "-normalize(NM * normal)", "the normal negated"),
 ("lit-vertex-wrong-order-skeleton", 'a', [("    vec4 vertexSCO = view * TG * vec4(vertex, 1.0);", "    vec4 vertexSCO = TG * view * vec4(vertex, 1.0);")], "vertex-wrong-order", "TG * view * vec4(vertex", "TG * view for the lit vertex"),
 ("lit-vertex-row-vector-inline", 'd', [("    vec4 vSCO = view * TG * vec4(vertex, 1.0);", "    vec4 vSCO = vec4(vertex, 1.0) * (view * TG);")], "vertex-row-vector", "vec4(vertex, 1.0) * (view * TG)", "vertex * matrix"),
 ("position-wrong-order-newer-skeleton", 'b', [("    gl_Position = proj * vertSCO;", "    gl_Position = TG * view * proj * vec4 (vertex, 1.0);")], "position-wrong-order", "TG * view * proj", "gl_Position with the product reversed"),
 ("position-proj-tg-view-skeleton", 'a', [("    gl_Position = proj * view * TG * vec4(vertex, 1.0);", "    gl_Position = proj * TG * view * vec4(vertex, 1.0);")], "position-proj-tg-view", "proj * TG * view", "proj * TG * view"),
 ("position-row-vector-inline", 'd', [("    gl_Position = proj * view * TG * vec4(vertex, 1.0);", "    gl_Position = vec4(vertex, 1.0) * proj * view * TG;")], "position-row-vector", "vec4(vertex, 1.0) * proj", "vertex * matrices"),
 ("v-reversed-skeleton", 'a', [("    vec3 V = normalize(-vertSCO.xyz);", "    vec3 V = normalize(vertSCO.xyz);")], "v-reversed|reflect-wrong-sign", "normalize(vertSCO.xyz)", "V towards the vertex"),
 ("light-row-vector-newer-skeleton", 'b', [("(view * vec4 (posFocus, 1.0)).xyz", "(vec4 (posFocus, 1.0) * view).xyz")], "light-row-vector", "vec4 (posFocus, 1.0) * view", "posFocus * view"),
 ("light-inverse-view-inline", 'd', [("    vec4 fSCO = view * vec4(posFocus, 1.0);", "    vec4 fSCO = inverse(view) * vec4(posFocus, 1.0);")], "light-times-inverse-view", "inverse(view) * vec4(posFocus", "inverse(view) for the light"),
 ("light-times-proj-skeleton", 'a', [("    vec4 focusSCO = view * vec4(posFocus, 1.0);", "    vec4 focusSCO = proj * view * vec4(posFocus, 1.0);")], "light-times-proj", "proj * view * vec4(posFocus", "proj * view for the light"),
 ("pair-specular-matamb-l-not-normalised-skeleton", 'a', [(A_SPEC, A_SPEC.replace("matspec", "matamb")), ("    vec3 L = normalize(focusSCO.xyz - vertexSCO.xyz);", "    vec3 L = focusSCO.xyz - vertexSCO.xyz;")], "l-not-normalised+specular-uses-matamb", "matamb * colFocus * shine", "two mistakes: matamb in the specular term and L not normalised"),
 ("pair-exponent-halved-no-ambient-newer-skeleton", 'b', [(B_SHINE, "    float shine = pow(max(0.0, dot(R, V)), matshin / 2.0);"), ("    fcolor = Ambient() + Difus", "    fcolor = Difus")], "no-ambient+exponent-halved", "matshin / 2.0", "two mistakes: the exponent halved and no ambient"),
 ("diffuse-condition-inverted-newer-skeleton", 'b', [("    if (dot (L, NormSCO) > 0)", "    if (dot (L, NormSCO) < 0)")], "diffuse-condition-inverted", "if (dot (L, NormSCO) < 0)", "if (dot(N, L) < 0) around the diffuse term"),
 ("specular-abs-newer-skeleton", 'b', [(B_SHINE, "    float shine = pow(abs(dot(R, V)), matshin);"), ("    if (dot(R, V) < 0)\n      return colRes;\n", "")], "specular-abs", "pow(abs(dot(R, V))", "abs(dot(R, V)) with its check removed"),
 # Locals named in Spanish, with max() clamps: the terms on lines of their own.
 ("specular-matamb-locals", 'e', [(E_SPEC, E_SPEC.replace("matspec", "matamb"))], "specular-uses-matamb", "colorFoco * matamb * especular", "matamb in the specular term"),
 ("diffuse-matspec-locals", 'e', [(E_DIF, E_DIF.replace("matdiff", "matspec"))], "diffuse-uses-matspec", "colorFoco * matspec * difuso", "matspec in the diffuse term"),
 ("ambient-matdiff-locals", 'e', [(E_AMB, E_AMB.replace("matamb", "matdiff"))], "ambient-uses-matdiff", "luzAmbiente * matdiff", "matdiff in the ambient term"),
 ("specular-ambient-light-locals", 'e', [(E_SPEC, E_SPEC.replace("colorFoco", "luzAmbiente"))], "specular-uses-ambient-light", "luzAmbiente * matspec * especular", "the ambient light in the specular term"),
 ("exponent-doubled-locals", 'e', [(E_POW, E_POW.replace("matshin);", "2.0 * matshin);"))], "exponent-doubled", "2.0 * matshin", "the exponent doubled"),
 ("pow-swapped-locals", 'e', [(E_POW, "        especular = pow(matshin, max(dot(r, v), 0.0));")], "pow-arguments-swapped-clamped", "pow(matshin, max", "pow(matshin, max(dot(R, V), 0))"),
 ("diffuse-abs-locals", 'e', [("    float difuso = max(dot(n, l), 0.0);", "    float difuso = abs(dot(n, l));")], "specular-without-n-dot-l-check+diffuse-abs", "abs(dot(n, l))", "abs(dot(N, L)), which also lets the specular condition through"),
 ("v-reversed-locals", 'e', [("    vec3 v = normalize(-pos.xyz);", "    vec3 v = normalize(pos.xyz);")], "v-reversed|reflect-wrong-sign", "vec3 v = normalize(pos.xyz)", "V towards the vertex"),
 ("normal-matrix-transpose-only-locals", 'e', [("    mat3 normalMatrix = inverse(transpose(mat3(view * TG)));", "    mat3 normalMatrix = transpose(mat3(view * TG));")], "normal-matrix-transpose-only", "normalMatrix = transpose", "transpose without inverse"),
 ("light-row-vector-locals", 'e', [("    vec3 luz = (view * vec4(posFoco, 1.0)).xyz;", "    vec3 luz = (vec4(posFoco, 1.0) * view).xyz;")], "light-row-vector", "vec4(posFoco, 1.0) * view", "posFoco * view"),
 ("ambient-twice-locals", 'e', [("    fcolor = ambiente + colorDifuso + colorEspecular;", "    fcolor = ambiente + colorDifuso + colorEspecular + luzAmbiente * matamb;")], "ambient-twice", "+ luzAmbiente * matamb;", "the ambient added a second time"),
 ("specular-times-ndotl-locals", 'e', [(E_SPEC, "    vec3 colorEspecular = colorFoco * matspec * especular * difuso;")], "specular-times-n-dot-l", "especular * difuso", "the specular term times dot(N, L)"),
 ("lit-vertex-wrong-order-locals", 'e', [("    vec4 pos = view * TG * vec4(vertex, 1.0);", "    vec4 pos = TG * view * vec4(vertex, 1.0);")], "vertex-wrong-order", "vec4 pos = TG * view", "TG * view for the vertex (its gl_Position = proj * pos is off too)"),
 # The lab's pseudocode names (N, Ia, If) with one helper and += accumulation.
 ("specular-no-light-colour-pseudocode", 'p', [(P_SPEC, "            c += matspec * pow(RV, matshin);")], "specular-without-light-colour", "c += matspec * pow", "the specular term without If"),
 ("ambient-matspec-pseudocode", 'p', [(P_AMB, P_AMB.replace("matamb", "matspec"))], "ambient-uses-matspec", "Ia * matspec", "matspec in the ambient term"),
 ("diffuse-no-material-pseudocode", 'p', [(P_DIF, "        c += If * NL;")], "diffuse-without-material", "c += If * NL;", "the diffuse term without matdiff"),
 ("specular-assigned-pseudocode", 'p', [(P_SPEC, "            c = If * matspec * pow(RV, matshin);")], "specular-replaces-colour", "c = If * matspec * pow", "= where += was meant for the specular term"),
 ("diffuse-assigned-pseudocode", 'p', [(P_DIF, "        c = If * matdiff * NL;")], "diffuse-replaces-ambient", "c = If * matdiff * NL;", "= where += was meant for the diffuse term"),
 ("specular-times-nl-pseudocode", 'p', [(P_SPEC, "            c += If * matspec * pow(RV, matshin) * NL;")], "specular-times-n-dot-l", "pow(RV, matshin) * NL", "the specular term times N.L"),
 ("exponent-halved-pseudocode", 'p', [(P_SPEC, "            c += If * matspec * pow(RV, matshin / 2.0);")], "exponent-halved", "matshin / 2.0", "the exponent halved"),
 ("diffuse-condition-inverted-pseudocode", 'p', [("    if (NL > 0.0)", "    if (NL < 0.0)")], "diffuse-condition-inverted", "if (NL < 0.0)", "if (N.L < 0) around the diffuse term"),
 ("normal-matrix-view-only-pseudocode", 'p', [("    mat3 NormalMatrix = inverse (transpose (mat3 (view*TG)));", "    mat3 NormalMatrix = inverse (transpose (mat3 (view)));")], "normal-matrix-from-view-only", "mat3 (view)))", "the normal matrix of view alone"),
 ("v-reversed-pseudocode", 'p', [("        vec3 v = normalize(-vertexSCO.xyz);", "        vec3 v = normalize(vertexSCO.xyz);")], "v-reversed|reflect-wrong-sign", "vec3 v = normalize(vertexSCO.xyz)", "V towards the vertex"),
 ("light-inverse-view-pseudocode", 'p', [("    vec4 focusSCO = view* vec4 (posFocus, 1.0);", "    vec4 focusSCO = inverse(view) * vec4 (posFocus, 1.0);")], "light-times-inverse-view", "inverse(view) * vec4 (posFocus", "inverse(view) for the light"),
 ("early-return-black-pseudocode", 'p', [("    vec3 c = Ia * matamb;\n    float NL = dot(NormSCO, LSCO);\n", "    float NL = dot(NormSCO, LSCO);\n    if (NL < 0.0)\n        return vec3(0.0);\n    vec3 c = Ia * matamb;\n")], "back-faces-black", "return vec3(0.0);", "return black where N.L < 0, before the ambient"),
 # Outside the error model: localised by term.
 ("specular-doubled-inline", 'd', [(D_SPEC, "            fcolor += 2.0 * matspec * colFocus * pow(RdotV, matshin);")], "localised:specular", None, "the specular term doubled"),
 ("diffuse-squared-skeleton", 'a', [(A_LAMB, "        colRes = colRes + colFocus * matdiff * dot(L, NormSCO) * dot(L, NormSCO);")], "localised:diffuse", None, "dot(N, L) squared"),
 ("ambient-halved-newer-skeleton", 'b', [(B_AMB, "    return 0.5 * llumAmbient * matamb;")], "localised:ambient", None, "the ambient term halved"),
]
out = here
os.makedirs(out + '/shaders', exist_ok=True)
rows = ["path\texpected\tline\tmistake"]
for i, (name, base, subs, expected, marker, what) in enumerate(cases, 1):
    text = bases[base]
    for old, new in subs:
        assert text.count(old) == 1, (name, old)
        text = text.replace(old, new)
    line = '-'
    if marker is not None:
        hits = [n for n, l in enumerate(text.split('\n'), 1) if marker in l]
        assert len(hits) == 1, (name, marker, hits)
        line = str(hits[0])
    path = f"shaders/{i:02d}-{name}.vert"
    open(out + '/' + path, 'w').write(text)
    rows.append(f"{path}\t{expected}\t{line}\t{what}")
open(out + '/expected.tsv', 'w').write('\n'.join(rows) + '\n')
print(len(cases), "cases")
