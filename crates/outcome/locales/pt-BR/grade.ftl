# As mensagens do corretor aos alunos, em português do Brasil, no vocabulário da aula
# "Sombreamento e Iluminação". Todo identificador daqui existe em en/grade.ftl com os mesmos
# argumentos (um teste confere: crates/grade/tests/locales.rs).

## Etapa de leitura
read-not-found = { $file }: não foi possível ler o arquivo ({ $reason }); confira o caminho
read-not-utf8 = { $file }:{ $line }:{ $column }: o arquivo não é texto UTF-8; salve-o como UTF-8 e entregue-o de novo
read-empty = { $file }: o arquivo está vazio; comece a partir de templates/pt-BR/{ $model }.wgsl
read-too-large = { $file }: o arquivo tem { $bytes } bytes, acima do limite de { $limit } bytes; um shader tem poucos KB — entregue apenas o shader
read-not-regular = { $file }: não é um arquivo comum ({ $kind }); entregue um arquivo .wgsl

## Etapa de validação
validate-error = { $file }:{ $line }:{ $column }: o shader não é WGSL válido: { $what }
validate-error-nowhere = { $file }: o shader não é WGSL válido: { $what }
validate-too-large = { $file }: { $bytes } bytes de WGSL é mais do que este corretor analisa ({ $limit } bytes); entregue apenas o shader

## Etapa de interface (verificações estáticas e o contrato)
# Uma mensagem por problema do crate shaders (`lint-{id}`, `interface-{id}`), com seus campos como
# argumentos: um campo ausente é `none`, um estágio é vertex, fragment, compute ou other.
lint-loop-never-ends = { $file }:{ $line }:{ $column }: este laço nunca termina: nada nele sai do laço (nenhum `break`, `break if`, `return` ou `discard` pode ser alcançado), então numa GPU `{ $function }` nunca terminaria; dê ao laço uma condição que se torne falsa
lint-loop-too-long = { $file }:{ $line }:{ $column }: este laço pode rodar até { $iterations } vezes para cada vértice ou pixel (contando os laços em volta dele e os das funções que ele chama), mas um shader pode rodar no máximo { $limit }, então numa GPU de verdade `{ $function }` demoraria demais (um renderizador por software interrompe esses laços, então as imagens podem até parecer certas); percorra só as luzes em uso: `for (var j = 0u; j < lighting.count; j++)`
lint-loop-bound-unknown = { $file }:{ $line }:{ $column }: o shadecheck não consegue saber quantas vezes este laço roda, então numa GPU de verdade `{ $function }` poderia nunca terminar; escreva-o como `for (var j = 0u; j < lighting.count; j++)`: um contador alterado só pelo próprio passo (`j++`), comparado com uma constante ou com `lighting.count`, para que o shadecheck veja que ele roda no máximo { $limit } vezes para cada vértice ou pixel
lint-function-memory-too-large = { $file }:{ $line }:{ $column }: as variáveis de `{ $function }` ocupam { $bytes } bytes para cada vértice ou pixel (`{ $variable }` é a maior), mas um shader pode usar no máximo { $limit }; diminua o array
lint-override-without-value = { $file }:{ $line }:{ $column }: `override { $name }` não tem valor, e o renderizador não define nenhum, então o shader não poderia rodar; dê um valor a ele (`override { $name }: u32 = 4u;`) ou torne-o um `const`
lint-private-memory-too-large = { $file }:{ $line }:{ $column }: as variáveis `var<private>` ocupam { $bytes } bytes para cada vértice ou pixel (`{ $variable }` é a maior), mas um shader pode usar no máximo { $limit }; diminua o array
interface-missing-entry-point = { $file }: o { $stage ->
    [vertex] vertex shader
   *[other] fragment shader
  } deve ser o ponto de entrada `{ $stage ->
    [vertex] @vertex
    [fragment] @fragment
    [compute] @compute
   *[other] (outro estágio)
  } fn { $name }`; nenhum está declarado
interface-wrong-stage = { $file }: `{ $name }` deve ser declarado com { $expected ->
    [vertex] @vertex
    [fragment] @fragment
    [compute] @compute
   *[other] (outro estágio)
  } (está declarado com { $found ->
    [vertex] @vertex
    [fragment] @fragment
    [compute] @compute
   *[other] (outro estágio)
  })
interface-missing-uniform = { $file }: o bloco uniform `{ $block }` deve ser declarado como `@group({ $group }) @binding({ $binding }) var<uniform>` (copie a declaração de shaders/contract.wgsl)
interface-not-uniform = { $file }: @group({ $group }) @binding({ $binding }) deve ser o uniform `var<uniform>` do tipo `{ $block }`, não `var<{ $found }>`
interface-wrong-layout = { $file }: o uniform em @group({ $group }) @binding({ $binding }) deve ter o layout do `{ $block }` do contrato (copie a struct de shaders/contract.wgsl): { $detail }
interface-unexpected-binding = { $file }: @group({ $group }) @binding({ $binding }) (`{ $type }`) não está no contrato: o renderizador só fornece os uniforms em @group(0) @binding(0), (1) e (2); remova-o
interface-missing-attribute = { $file }: o vertex shader deve ler o atributo por vértice { $attribute } em @location({ $location }) (o ARRAY BUFFER { $attribute } da aula)
interface-wrong-attribute-type = { $file }: o atributo { $attribute } em @location({ $location }) deve ser lido como `vec3<f32>`, não `{ $found }`
interface-unexpected-attribute = { $file }: o vertex shader lê um atributo em @location({ $location }) (`{ $type }`), mas os únicos ARRAY BUFFERs são a posição em @location(0) e a normal em @location(1)
interface-missing-clip-position = { $file }: o vertex shader deve escrever a posição no espaço de recorte (clip space) numa saída marcada `@builtin(position)`
interface-varying-not-written = { $file }: o fragment shader lê o varying @location({ $location }) (`{ $fragment }`), mas o vertex shader não o escreve: todo varying deve ser escrito por `vs_main`
interface-varying-type-mismatch = { $file }: o varying @location({ $location }) é escrito pelo vertex shader como `{ $vertex }`, mas lido pelo fragment shader como `{ $fragment }`: os dois lados precisam usar o mesmo tipo
interface-wrong-colour-output = { $file }: o fragment shader deve retornar a cor como `@location(0) vec4<f32>` (alfa 1){ $found ->
    [none] ; ele não retorna nada em @location(0)
   *[other] , não `{ $found }`
  }
interface-wrong-member-name = { $file }: no uniform `{ $block }` em @group({ $group }) @binding({ $binding }), { $found-belongs-at ->
    [none] o campo no byte { $offset } deve se chamar `{ $expected }`{ $meaning ->
        [none] {""}
       *[other] {" "}({ $meaning })
      }, não `{ $found }` (copie a struct de shaders/contract.wgsl)
   *[other] o byte { $offset } guarda `{ $found }`, mas o contrato põe `{ $expected }`{ $meaning ->
        [none] {""}
       *[other] {" "}({ $meaning })
      } ali e `{ $found }` no byte { $found-belongs-at }: `{ $expected }` e `{ $found }` estão um no lugar do outro (copie a struct de shaders/contract.wgsl)
  }
interface-wrong-member-type = { $file }: no uniform `{ $block }` em @group({ $group }) @binding({ $binding }), `{ $member }`{ $meaning ->
    [none] {""}
   *[other] {" "}({ $meaning })
  } deve ser `{ $expected }`, não `{ $found }`: o renderizador o escreve como `{ $expected }` (copie a struct de shaders/contract.wgsl)
interface-uniform-not-bound = { $file }: `{ $name }` está declarado como `{ $kind }`, então os valores que o renderizador define para cada cena nunca chegam a ele: { $block-lowercase ->
    [transforms] as transformações
    [lighting] a iluminação
    [material] o material
   *[other] { $block-lowercase }
  } deve ser o uniform `@group({ $group }) @binding({ $binding }) var<uniform> { $variable }: { $block }` (copie a declaração de shaders/contract.wgsl)
interface-colour-at-wrong-location = { $file }: o fragment shader retorna sua cor em @location({ $location }) (`{ $type }`), mas o renderizador lê a cor só de @location(0): declare-a como `-> @location(0) vec4<f32>`
# Qualquer outro problema, já em palavras (`what`).
interface-problem = { $file }: { $what }

## Cenas
scene-pass = passou: erro máximo { $error } dentro da tolerância { $tolerance }
scene-pass-reading = passou com uma leitura de Phong aceita pelo contrato ({ $reading ->
    [unnormalized] K·N não normalizada por vértice
    [object-space] a normal do objeto, com K aplicada por fragmento
   *[other] { $reading }
  }): erro máximo { $error } dentro de { $tolerance }
scene-note-canvas = num canvas WebGL esta cena pareceria certa: todas as diferenças estão em valores de cor abaixo de 0 ou acima de 1 (ou NaN), que um canvas de 8 bits corta. A equação de cor nunca dá tais valores aqui, então a cena continua reprovada: limite cada termo onde a aula limita (max(N·L, 0), max(R·E, 0))
scene-fail = o erro máximo { $error } no pixel ({ $x }, { $y }) é { $ratio } vezes a tolerância { $tolerance }
scene-fail-exempt = { $count ->
    [one] 1 pixel numa aresta tem
   *[other] { $count } pixels numa aresta têm
  } a cor errada: em ({ $x }, { $y }) ela difere em { $error }, acima da tolerância { $tolerance } (um pixel numa aresta pode ser desenhado ou não, mas onde é desenhado sua cor tem de estar certa)
scene-fail-coverage = a imagem cobre outros pixels que a referência: { $count ->
    [one] 1 pixel difere
   *[other] { $count } pixels diferem
  } na cobertura
nonfinite-pixels = { $count ->
    [one] 1 pixel é NaN ou infinito
   *[other] { $count } pixels são NaN ou infinitos
  } (o primeiro em x = { $x }, y = { $y })
scene-timed-out = tempo esgotado na cena { $scene } após { $seconds } s (o limite para a entrega inteira); confira se todo laço termina
scene-not-run = não renderizada: o tempo acabou antes desta cena
scene-error = não pôde ser renderizada: { $what }

## Resultado geral
summary-passed = todas as { $total } cenas passam: { $score } de { $max } pontos
summary-failed = { $passed } de { $total } cenas passam: { $score } de { $max } pontos
summary-rejected = rejeitado antes da renderização: { $count ->
    [one] 1 problema
   *[other] { $count } problemas
  } a corrigir (o primeiro: { $first })
summary-timed-out-early = tempo esgotado após { $seconds } s, antes de qualquer cena ser renderizada (enquanto o shader era lido, traduzido e verificado, ou as cenas carregadas); nenhuma cena passa
summary-timed-out = tempo esgotado na cena { $scene } após { $seconds } s; { $passed } de { $total } cenas passam
summary-tool-error = o corretor não conseguiu avaliar esta entrega: { $what }
summary-not-done = parece inacabado (ainda renderiza o que o template renderiza): { $passed } de { $total } cenas passam

## Dicas
hint-mistake = as imagens correspondem a este erro: { $name } (distância { $distance }, contra { $reference } das imagens corretas)
hint-mistake-likely = as imagens se parecem mais com este erro, mas ele não explica tudo: { $name } (distância { $distance }, contra { $reference } das imagens corretas)
hint-or-equally = {" "}— ou, com exatamente as mesmas imagens: { $other }
hint-mistakes = as imagens correspondem a estes dois erros cometidos juntos: { $name } (distância { $distance }, contra { $reference } das imagens corretas)
hint-mistakes-likely = as imagens se parecem mais com estes dois erros cometidos juntos, mas eles não explicam tudo: { $name } (distância { $distance }, contra { $reference } das imagens corretas)
hint-two-mistakes = { $first }, e também { $second }
hint-two-mistakes-advice = { $first }; e depois { $second }
hint-wrong-model = estas imagens são de { $submitted ->
    [phong] sombreamento de Phong
    [gouraud] sombreamento de Gouraud
   *[other] { $submitted }
  }, mas foi pedido { $expected ->
    [phong] sombreamento de Phong
    [gouraud] sombreamento de Gouraud
   *[other] { $expected }
  }
hint-wrong-model-advice = { $expected ->
    [phong] o sombreamento de Phong calcula a cor por fragmento: passe a posição no espaço do olho e a normal como varyings e ilumine cada fragmento com a normal renormalizada
   *[gouraud] o sombreamento de Gouraud calcula a cor por vértice: ilumine cada vértice em vs_main e passe a cor como varying
  }
hint-unfinished = as imagens mostram só a componente ambiente: as luzes (a reflexão difusa de Lambert e a componente especular de Phong) ainda não são calculadas
hint-unfinished-advice = siga os TODOs de templates/pt-BR/{ $model }.wgsl: para cada luz j < lighting.count, some C_m,d * C_l,d * max(n·l, 0) e a componente especular, multiplicadas pela atenuação
hint-rounding = toda cena reprovada é mal condicionada para a aritmética de 32 bits, e suas imagens estão tão perto da referência quanto o arredondamento explica: nenhum erro é apontado
hint-rounding-advice = nada a corrigir nestas cenas: a falha delas é o arredondamento da GPU (veja a nota de cada cena); avalie com as cenas do catálogo ou consulte seu professor
hint-term = nenhum erro conhecido explica as imagens; a componente { $term ->
    [ambient] ambiente
    [diffuse] difusa
    [specular] especular
   *[other] { $term }
  } parece multiplicada por { $factor } (o resto confere)
hint-term-advice = { $term ->
    [ambient] confira a componente ambiente C_a * I_a (material.ambient vezes lighting.ambient)
    [diffuse] confira a reflexão difusa de Lambert C_m,d * C_l,d * max(n·l, 0): o vetor normal, o vetor da luz l e as cores
   *[specular] { $reflection ->
        [blinn-phong] confira a componente especular de Blinn C_m,s * C_l,s * max(n·h, 0)^n com h = normalize(l + e), e = normalize(−p)
       *[other] confira a componente especular de Phong C_m,s * C_l,s * max(r·e, 0)^n com r = 2(n·l)n − l, e = normalize(−p)
    }
  }
hint-term-missing = nenhum erro conhecido explica as imagens; falta nelas a componente { $term ->
    [ambient] ambiente
    [diffuse] difusa
    [specular] especular
   *[other] { $term }
  } (o resto confere), que o modelo { $reflection } tem
hint-term-extra = nenhum erro conhecido explica as imagens; elas têm uma componente { $term ->
    [ambient] ambiente
    [diffuse] difusa
    [specular] especular
   *[other] { $term }
  } (×{ $factor } da do contrato) que o modelo { $reflection } não tem
hint-term-extra-advice = o modelo do exercício não tem a componente { $term ->
    [ambient] ambiente
    [diffuse] difusa
    [specular] especular
   *[other] { $term }
  }: retire-a da sua equação da cor
hint-unexplained = nenhum erro conhecido explica as imagens; o erro é maior nesta região: { $region }
hint-unexplained-advice = compare sua equação da cor com a do contrato, termo a termo, na cena { $scene }
region-lit-side = lado iluminado
region-unlit-side = lado não iluminado
region-highlight = realce especular
region-silhouette = silhueta
region-non-finite = pixels NaN ou infinitos (procure pow de um número negativo, 0/0 ou normalize de um vetor nulo)

## Uma turma inteira
batch-outside = { $file }: um link para um arquivo fora da pasta da turma; ele não é lido — entregue o próprio arquivo
batch-no-shader = { $file }: uma pasta de aluno sem phong.wgsl, gouraud.wgsl ou um único arquivo .wgsl
batch-dangling = { $file }: um link para um arquivo que não existe; ele não é lido — entregue o próprio arquivo
batch-several-shaders = { $file }: uma pasta de aluno com { $count } entregas ({ $files }) e nenhuma com o nome do seu modelo: chame-as de phong.wgsl e gouraud.wgsl (ou .vert/.frag, .html), ou deixe só uma

## As palavras do próprio terminal
term-graded-as = { $file } como { $model } em { $adapter }
term-hint = dica
term-images = imagens das cenas que falharam: { $dir }
term-images-how = imagens das cenas que falharam: acrescente --artifacts PASTA (as imagens) ou --report PASTA (uma página com elas)
term-status = { $status ->
    [passed] APROVADO
    [failed] REPROVADO
    [rejected] REJEITADO
   *[other] ERRO DO CORRETOR
  }
term-scene-status = { $status ->
    [pass] PASSOU
    [fail] FALHOU
    [timed-out] TEMPO ESGOTADO
    [not-run] NÃO EXECUTADA
   *[other] ERRO
  }
term-skipped = PULADA

## Detalhes da dica (relatórios)
hint-confidence = { $confidence ->
    [sure] certa
    [likely] provável
   *[other] fraca
  }
diagnosis-wrong-model = o modelo { $submitted ->
    [gouraud] de Gouraud
   *[phong] de Phong
  } entregue no lugar do { $expected ->
    [gouraud] de Gouraud
   *[phong] de Phong
  }
diagnosis-term = componente { $term ->
    [ambient] ambiente
    [diffuse] difusa
   *[specular] especular
  } × { $factor }
diagnosis-unfinished = inacabado (só a componente ambiente)
diagnosis-rounding = arredondamento (cenas mal condicionadas)
diagnosis-unexplained = sem explicação

# A course platform's question (PrairieLearn's question.html, written by `shadecheck kit`): what to hand in.
kit-question-ask = Escreva { $files } para esta tarefa, mantendo os bindings, as entradas de vértice e os pontos de entrada do contrato (`shadecheck template contract`). Cada entrega é renderizada nas cenas do catálogo e comparada com a referência; uma cena reprovada diz por quanto, e a dica nomeia o erro que as imagens mostram.
kit-question-ask-glsl = Escreva { $files } para esta tarefa em GLSL ES, mantendo os nomes do código inicial para os uniforms, atributos e varyings. Cada entrega é renderizada nas cenas do catálogo e comparada com a referência; uma cena reprovada diz por quanto, e a dica nomeia o erro que as imagens mostram.
# A execução de uma página WebGL, no terminal.
term-page-errors = { $count ->
    [one] o erro de JavaScript da página:
   *[other] os { $count } erros de JavaScript da página:
  }
term-page-refused = { $count ->
    [one] uma requisição recusada (a página só pode ler a sua própria pasta):
   *[other] { $count } requisições recusadas (a página só pode ler a sua própria pasta):
  }
term-page-dialogs = { $count ->
    [one] um diálogo ou pop-up descartado:
   *[other] { $count } diálogos ou pop-ups descartados:
  }
