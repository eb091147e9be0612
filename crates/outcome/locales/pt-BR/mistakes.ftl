# Os erros conhecidos: um nome (qual é o erro, nas palavras da aula) e uma dica (o que fazer).
# Os ids são os de grade::mistakes::KNOWN e os de en/mistakes.ftl; um teste falha se faltar ou sobrar um.

## Normais

mistake-normal-by-modelview-name = vetor normal transformado pela matriz modelview em vez da matriz normal K = (M⁻¹)ᵀ
mistake-normal-by-modelview-hint = transforme as normais com a matriz normal K = (M⁻¹)ᵀ (transforms.normal_matrix): com uma escala não uniforme, a própria M faz com que deixem de ser perpendiculares à superfície

mistake-normal-not-normalized-name = vetor normal não normalizado depois da matriz normal K (sombreamento de Gouraud)
mistake-normal-not-normalized-hint = K = (M⁻¹)ᵀ não preserva comprimentos quando M muda a escala: normalize K·N antes de iluminar o vértice, n = normalize(K·N)

mistake-phong-not-renormalized-name = vetor normal não renormalizado por fragmento (sombreamento de Phong)
mistake-phong-not-renormalized-hint = a interpolação encurta a normal entre os vértices: normalize-a de novo no fragment shader

## Os vetores R e E

mistake-reflection-sign-name = vetor de reflexão com o sinal trocado (−R em vez de R)
mistake-reflection-sign-hint = R é L refletido em torno de N, apontando para fora da superfície: R = 2(L·N)N − L; o reflect(l, n) do WGSL é l − 2(n·l)n = −R, então use reflect(-l, n) ou escreva a fórmula

mistake-eye-vector-sign-name = vetor do olho E apontando para longe do olho
mistake-eye-vector-sign-hint = no espaço do olho a câmera fica na origem, então o vetor do ponto p da superfície até o olho é E = normalize(−p)

mistake-blinn-half-vector-name = vetor intermediário H de Blinn usado em vez do vetor de reflexão R
mistake-blinn-half-vector-hint = a componente especular de Phong da aula é max(R·E, 0)ⁿ com R = 2(L·N)N − L; (N·H)ⁿ com H = normalize(L + E) é o modelo de Blinn-Phong, cujo realce especular é mais largo

## O modelo de reflexão: a componente especular de outro modelo

mistake-specular-in-lambert-name = um realce especular num exercício de Lambert
mistake-specular-in-lambert-hint = o modelo de Lambert é só ambiente + difusa: cor = C_a·I_a + Σ att·C_d·I_d·max(N·L, 0); uma superfície fosca não tem realce, então retire a componente especular (e o seu pow)
mistake-phong-for-blinn-name = vetor de reflexão R de Phong usado em vez do vetor intermediário H de Blinn
mistake-phong-for-blinn-hint = o exercício é de Blinn-Phong: a componente especular é max(N·H, 0)ⁿ com H = normalize(L + E), a direção a meio caminho entre a luz e o olho; max(R·E, 0)ⁿ é a de Phong, cujo realce é mais estreito

## Limites (max) e condições

mistake-specular-unclamped-name = cosseno especular sem limite: pow(r·e, n) sem max(r·e, 0)
mistake-specular-unclamped-hint = onde R·E < 0 o observador está fora do realce especular: eleve max(R·E, 0) ao brilho n (pow de um número negativo é indefinido e dá NaN)

mistake-diffuse-unclamped-name = reflexão difusa de Lambert sem limite: n·l sem max(n·l, 0)
mistake-diffuse-unclamped-hint = uma superfície voltada para o lado oposto da luz (N·L < 0) não recebe luz difusa: a reflexão de Lambert é C_m · C_l · max(N·L, 0), nunca negativa

mistake-specular-unguarded-name = componente especular sem a condição n·l > 0
mistake-specular-unguarded-hint = uma luz atrás da superfície (n·l ≤ 0) não produz realce especular: some a componente especular só quando n·l > 0

## O expoente de brilho

mistake-shininess-off-by-one-name = expoente de brilho errado por um
mistake-shininess-off-by-one-hint = a componente especular é max(r·e, 0) elevado exatamente ao brilho n do material

mistake-shininess-halved-name = expoente de brilho pela metade
mistake-shininess-halved-hint = a componente especular de Phong é max(R·E, 0)ⁿ com o próprio brilho n do material, não n/2: um expoente menor alarga o realce especular

## As cores das componentes

mistake-ambient-missing-name = falta a componente ambiente
mistake-ambient-missing-hint = comece a cor pela componente ambiente C_a · I_a (material.ambient * lighting.ambient): sem ela o lado não iluminado fica preto

mistake-ambient-uses-diffuse-name = componente ambiente calculada com a cor difusa
mistake-ambient-uses-diffuse-hint = a componente ambiente usa a cor ambiente do material: C_a · I_a = material.ambient * lighting.ambient, não material.diffuse

mistake-specular-uses-diffuse-name = componente especular calculada com a cor difusa
mistake-specular-uses-diffuse-hint = a componente especular de Phong usa a cor especular do material C_m,s (material.specular) vezes a cor especular da luz, não a cor difusa

## Atenuação

mistake-attenuation-ignored-name = luz posicional sem atenuação
mistake-attenuation-ignored-hint = multiplique a componente difusa e a especular de cada luz posicional por att = 1/(kc + kl d + kq d²), com d a distância do ponto da superfície até a luz

mistake-attenuation-inverse-square-name = atenuação 1/d² em vez de 1/(kc + kl d + kq d²)
mistake-attenuation-inverse-square-hint = use os coeficientes da própria luz, (kc, kl, kq) = light.attenuation: att = 1/(kc + kl d + kq d²), não o 1/d² da física

mistake-directional-attenuated-name = luz direcional atenuada
mistake-directional-attenuated-hint = só as luzes posicionais (w = 1) são atenuadas por 1/(kc + kl d + kq d²); uma luz direcional tem att = 1

mistake-attenuation-kl-kq-swapped-name = coeficientes de atenuação linear e quadrático trocados
mistake-attenuation-kl-kq-swapped-hint = light.attenuation é (kc, kl, kq), nesta ordem: att = 1/(kc + kl d + kq d²), kl multiplica d e kq multiplica d²

## Luzes

mistake-light-by-modelview-name = posição da luz transformada de novo pela matriz modelview
mistake-light-by-modelview-hint = as luzes já chegam no espaço do olho: use light.position como está, sem multiplicá-la pela modelview M

mistake-directional-sign-name = vetor da luz direcional tomado como apontando para a fonte de luz
mistake-directional-sign-hint = o vetor de uma luz direcional é a direção em que a sua luz segue: l = normalize(-position.xyz)

mistake-only-light-zero-name = só a primeira luz é usada
mistake-only-light-zero-hint = some a componente difusa e a especular de cada luz em uso: percorra j a partir de 0 enquanto j < lighting.count

mistake-ignores-light-count-name = as quatro posições de luz acesas, ignorando lighting.count
mistake-ignores-light-count-hint = percorra só as luzes em uso, j < lighting.count; as outras posições não guardam nenhuma luz de verdade

## Interpolação

mistake-screen-space-interpolation-name = varyings interpolados no espaço da tela (@interpolate(linear))
mistake-screen-space-interpolation-hint = deixe os varyings com a interpolação padrão do WGSL, correta em perspectiva: @interpolate(linear) interpola no espaço da tela e deforma o sombreamento dos triângulos vistos de viés
