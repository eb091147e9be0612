# A WebGL page's own computations (crates/page): the normal matrix it sets at each draw.
page-normal-matrix-pass = desenho { $draw }: a matriz normal é K = (M⁻¹)ᵀ da matriz modelview
page-normal-matrix-fail = desenho { $draw }: a matriz normal não é K = (M⁻¹)ᵀ da matriz modelview (erro relativo { $error })
page-normal-matrix-singular = desenho { $draw }: a matriz modelview é singular (uma escala zero?), então não tem matriz normal
page-normal-matrix-shape = desenho { $draw }: a matriz modelview tem { $model_view } elementos e a matriz normal { $normal }; uma mat4 tem 16, uma mat3 9
page-normal-matrix-modelview = a matriz normal é a própria matriz modelview M: sob uma escala não uniforme, M inclina as normais para fora da superfície; envie K = (M⁻¹)ᵀ (inverta e depois transponha)
page-normal-matrix-inverse = a matriz normal é M⁻¹, invertida mas não transposta: transponha também, K = (M⁻¹)ᵀ
page-normal-matrix-transpose = a matriz normal é Mᵀ, transposta mas não invertida: inverta antes, K = (M⁻¹)ᵀ
page-normal-matrix-identity = a matriz normal é a identidade: nunca foi definida, ou foi definida uma vez como I; calcule K = (M⁻¹)ᵀ a partir da matriz modelview antes de cada desenho
page-normal-matrix-stale = a matriz normal é a K da matriz modelview do desenho { $draw }: calcule-a de novo toda vez que a matriz modelview mudar
page-normal-matrix-unchanged = a matriz normal é a mesma do desenho { $draw }, embora a matriz modelview tenha mudado: foi definida uma vez e nunca atualizada; calcule K = (M⁻¹)ᵀ de novo toda vez que M mudar
page-normal-matrix-other = a matriz normal não é M, M⁻¹, Mᵀ nem I: calcule K = (M⁻¹)ᵀ a partir da matriz modelview do mesmo desenho
page-normals-pass = as normais dos { $vertices } vértices são as da aula: N = N1 + N2 + … das faces ao redor de cada vértice, normalizada
page-normals-fail = as normais não são as da aula (no vértice { $vertex }, diferença de { $error })
page-normals-shape = { $positions } posições mas { $normals } normais: o buffer de normais precisa de uma normal por vértice
page-normals-not-normalized = as normais apontam na direção certa mas não têm comprimento 1: normalize cada soma N = N1 + N2 + … antes de enviá-la
page-normals-inwards = as normais apontam para dentro da superfície: faça o produto vetorial como (B − A) × (C − A) para triângulos no sentido anti-horário (ou inverta a ordem)
page-normals-one-face = cada vértice tem a normal de uma só das suas faces: some as normais de todas as faces ao redor do vértice (N = N1 + N2 + …) e normalize
page-normals-not-merged = os vértices numa mesma posição nunca foram unidos: cada cópia ficou com a normal do seu triângulo, e a superfície parece facetada; some as faces ao redor de cada posição
page-normals-other = as normais não correspondem a nenhum erro comum: calcule a normal de cada face pelo produto vetorial de duas arestas, some-as em cada vértice compartilhado e normalize
# Uma página WebGL executada num navegador (crates/grade/src/grader/page.rs): suas verificações, ao lado das cenas dos shaders.
page-runs-description = A página executa: desenha um primeiro quadro com um programa ligado, sem erro de JavaScript não tratado
page-normals-description = As normais que a página envia são as da aula: N = N1 + N2 + … das faces ao redor de cada vértice, normalizada
page-normal-matrix-description = A matriz normal que a página define em cada desenho é K = (M⁻¹)ᵀ da sua matriz modelview
page-runs-pass = a página desenhou { $draws } { $draws ->
    [one] vez
   *[other] vezes
  } em { $frames } { $frames ->
    [one] quadro
   *[other] quadros
  } sem erro
page-timed-out = a página não terminou o primeiro quadro em { $seconds } s: procure um laço que nunca termina (no carregamento ou em requestAnimationFrame)
page-crashed = a página travou o navegador ({ $why }): ela pode estar alocando memória demais
page-js-error = erro de JavaScript em { $at }: { $error }{ $count ->
    [one] {""}
   *[other] {" "}({ $count } ao todo)
  }
page-draws-nothing = a página nunca chama drawArrays nem drawElements: nada foi desenhado para avaliar
page-draws-unlinked = o desenho { $draw } usa um programa que não foi ligado (ou nenhum): verifique gl.getProgramParameter(program, gl.LINK_STATUS) e os logs dos shaders
page-no-program = { $file }: nenhum programa de shaders foi compilado e ligado, e a página não tem elementos <script type="x-shader/…">
page-not-captured = não verificado: a página nunca desenhou um quadro para capturar
page-no-interface = não verificado: os nomes de atributos e uniforms da página não são de nenhuma interface que o avaliador conhece; a tarefa pode indicar a sua interface
page-normals-failed = desenho { $draw }: { $verdict }. { $hint }
page-normal-matrix-failed = { $verdict }. { $hint }
page-normal-matrix-all-pass = a matriz normal é K = (M⁻¹)ᵀ da matriz modelview em todos os { $draws } desenhos
page-normals-unreadable = desenho { $draw }: as normais não puderam ser lidas ({ $why })
page-normals-not-drawn = não verificado: nenhum desenho alimenta o atributo de normal { $name } a partir de um buffer
page-normal-matrix-none = não verificado: a interface da página não tem matriz normal
page-normal-matrix-not-set = não verificado: nenhum desenho define { $model_view } e { $normal } ao mesmo tempo
page-summary-passed = os shaders passam nas { $scenes } cenas e a página nas suas { $checks } verificações: { $score } de { $max } pontos
page-summary-failed = os shaders passam, mas { $count ->
    [one] uma verificação da página falha
   *[other] { $count } verificações da página falham
  }: { $score } de { $max } pontos
page-normals-function-description = A função de normais da própria página, executada nas malhas do catálogo (uma esfera, um toro, um cubo), devolve as normais da aula
page-function-pass = { $name } devolve as normais da aula para todas as { $meshes } malhas do catálogo
page-function-fail = { $name } na malha { $mesh } do catálogo: { $why }
page-function-missing = { $name } não é uma função na página ({ $what }): a tarefa a pede com este nome
page-function-failed-to-run = { $name } não retornou: { $why }
page-function-unreadable = as respostas de { $name } não puderam ser lidas ({ $why })
page-canvas-description = A página como desenhada: o seu canvas após o primeiro quadro é a renderização de referência dos mesmos desenhos (os seus buffers e uniforms), como um canvas de 8 bits a mostra
page-canvas-pass = o canvas é a renderização de referência dos desenhos da própria página: no máximo { $error } códigos de diferença (tolerância { $tolerance }) em { $compared } pixels
page-canvas-fail = o canvas não é o que os desenhos da própria página deveriam mostrar: { $count } pixels diferem por mais de { $tolerance } códigos, no máximo { $error } (em { $x }, { $y }); os buffers e uniforms são os da página, então olhe os shaders e o estado do GL (viewport, teste de profundidade)
page-canvas-unreadable = não verificado: o desenho { $draw } não pode ser renderizado pela referência ({ $why })
page-canvas-k-translation = não verificado: a matriz normal que a página define carrega uma translação (a sua quarta coluna), que o K · vec4(N, 1.0) de um shader soma a toda normal; a verificação da matriz normal diz o que K deveria ser
page-normals-other-reading = as normais são a outra leitura de N = N1 + N2 + …: esta tarefa pede a soma das normais unitárias das faces (os slides) ou dos produtos vetoriais brutos (a função do livro); veja a tarefa e some como ela diz, depois normalize
# Os erros de uma página pelo nome, para o "o que a turma errou" da página da turma.
page-mistake-normals-not-normalized-name = as normais da página nunca normalizadas
page-mistake-normals-inwards-name = as normais da página apontando para dentro da superfície
page-mistake-normals-one-face-per-vertex-name = a normal de uma só face por vértice, nunca somadas
page-mistake-normals-not-merged-name = vértices na mesma posição nunca unidos (uma superfície facetada)
page-mistake-normals-other-reading-name = a outra leitura de N = N1 + N2 + …, não a da tarefa
page-mistake-normal-matrix-model-view-name = a matriz modelview M enviada como matriz normal
page-mistake-normal-matrix-inverse-not-transposed-name = M⁻¹ sem a transposta como matriz normal
page-mistake-normal-matrix-transpose-only-name = Mᵀ sem a inversa como matriz normal
page-mistake-normal-matrix-identity-name = a identidade como matriz normal
page-mistake-normal-matrix-stale-name = a matriz normal de um desenho anterior, nunca atualizada
page-mistake-normal-matrix-unchanged-name = uma matriz normal definida uma vez e nunca atualizada
