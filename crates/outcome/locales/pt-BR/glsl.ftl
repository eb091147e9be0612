# Mensagens do avaliador sobre submissões em GLSL ES (WebGL 1 e 2, nomes do WebGL Beginner's Guide), em
# português do Brasil. Mesmos identificadores e argumentos de en/glsl.ftl.

## Leitura dos arquivos
glsl-html-missing = { $file }: a página não tem shader de { $stage ->
    [vertex] vértice
   *[other] fragmento
  }; coloque-o num elemento <script type="{ $type }">, como nos exemplos do livro
glsl-html-several = { $file }:{ $line }:{ $column }: a página tem { $count } shaders de { $stage ->
    [vertex] vértice
   *[other] fragmento
  } ({ $ids }); entregue uma página com um shader de vértice e um de fragmento
glsl-pair-missing = { $file }: falta o shader de { $stage ->
    [vertex] vértice
   *[other] fragmento
  } { $partner }; uma submissão em GLSL é um par de arquivos com o mesmo nome (phong.vert e phong.frag) ou uma página HTML

## Validação como a de um navegador
glsl-version = { $file }:{ $line }:{ $column }: `#version { $version }` não é uma versão de WebGL; escreva `#version 300 es` (WebGL 2) ou nenhuma linha #version (WebGL 1, GLSL ES 1.00)
glsl-nul = { $file }:{ $line }:{ $column }: o shader de { $stage ->
    [vertex] vértice
   *[other] fragmento
  } contém um caractere NUL (byte 0), que o GLSL não permite; salve o arquivo de novo como texto simples
glsl-version-mismatch = { $file }: o shader de vértice é { $vertex } e o de fragmento { $fragment }; o WebGL só liga shaders da mesma versão
glsl-es = { $file }:{ $line }:{ $column }: o shader de { $stage ->
    [vertex] vértice
   *[other] fragmento
  } não é { $version } válido: { $message }
glsl-es-expected-semicolon = { $file }:{ $line }:{ $column }: o shader de { $stage ->
    [vertex] vértice
   *[other] fragmento
  } não é { $version } válido: falta um `;` depois de `{ $after }` (toda instrução e toda declaração terminam com `;`)
glsl-es-whole = { $file }: o shader de { $stage ->
    [vertex] vértice
   *[other] fragmento
  } não é { $version } válido: { $message }
glsl-es-link = { $file }: os dois shaders não se ligam: { $message }
glsl-es-unavailable = { $file }: o compilador de GLSL ES não iniciou; é uma falha do avaliador, avise o professor
glsl-no-main = { $file }: o shader de { $stage ->
    [vertex] vértice
   *[other] fragmento
  } não tem `void main()`

## A interface (os nomes do livro)
glsl-uniform-block = { $file }:{ $line }:{ $column }: `uniform { $name } {"{"} … {"}"}` é um bloco de uniforms; a interface { $profile } só tem uniforms soltos (uniform mat4 uMVMatrix; …)
glsl-unknown-uniform = { $file }:{ $line }:{ $column }: a interface { $profile } não tem o uniform `{ $name }`, então o avaliador não consegue defini-lo; os uniforms dela são { $names }
glsl-unknown-uniform-near = { $file }:{ $line }:{ $column }: a interface { $profile } não tem o uniform `{ $name }` (você quis dizer `{ $nearest }`?), então o avaliador não consegue defini-lo; os uniforms dela são { $names }
glsl-unknown-attribute = { $file }:{ $line }:{ $column }: não existe o atributo de vértice `{ $name }`; os atributos são { $names }
glsl-unknown-attribute-near = { $file }:{ $line }:{ $column }: não existe o atributo de vértice `{ $name }` (você quis dizer `{ $nearest }`?); os atributos são { $names }
glsl-uniform-type = { $file }:{ $line }:{ $column }: `{ $name }` ({ $meaning }) está declarado como { $declared }; a interface { $profile } o declara como { $expected }
glsl-attribute-type = { $file }:{ $line }:{ $column }: o atributo `{ $name }` ({ $meaning }) está declarado como { $declared }; declare-o como { $expected }
glsl-attribute-in-fragment = { $file }:{ $line }:{ $column }: `attribute { $name }` no shader de fragmento: atributos pertencem ao shader de vértice; repasse o valor numa varying
glsl-varying-missing = { $file }:{ $line }:{ $column }: o shader de fragmento lê a varying `{ $name }`, que o shader de vértice ({ $vertex }) nunca declara; declare-a lá com o mesmo nome e tipo
glsl-varying-type = { $file }:{ $line }:{ $column }: a varying `{ $name }` é { $fragment-type } aqui e { $vertex-type } no shader de vértice; uma varying tem o mesmo tipo nos dois

## Tradução para a GPU
glsl-translate = { $file }:{ $line }:{ $column }: o avaliador não consegue executar este shader de { $stage ->
    [vertex] vértice
   *[other] fragmento
  } na GPU: { $message }; reescreva esta linha de forma mais simples (um navegador talvez a aceite)
glsl-translate-internal = { $file }: o avaliador falhou ao traduzir o shader de { $stage ->
    [vertex] vértice
   *[other] fragmento
  } ({ $message }); é uma falha do avaliador, avise o professor

## Observações e cenas puladas
glsl-mediump = { $file }:{ $line }:{ $column }: observação: `mediump` tem 32 bits aqui, mas em muitos celulares tem 16, e um brilho especular concentrado aparece em faixas; use `precision highp float;` em shaders de fragmento que iluminam
glsl-language = { $version }, interface { $profile } ({ $most ->
    [1] uma luz
   *[other] até { $most } luzes
  } { $lights ->
    [directional] { $most ->
        [1] direcional
       *[other] direcionais
      }
    [positional] { $most ->
        [1] pontual
       *[other] pontuais
      }
   *[other] { $most ->
        [1] direcional ou pontual
       *[other] direcionais ou pontuais
      }
  }), { $named ->
    [yes] como o professor a nomeia (--interface ou a tarefa)
   *[other] reconhecida pelas declarações
  }: { $graded } de { $total } cenas podem ser desenhadas por ela
glsl-skip-lights = precisa de { $count } luzes; esta interface tem { $most ->
    [1] uma
   *[other] no máximo { $most }
  }
glsl-skip-positional = precisa de uma luz pontual; as luzes que esta interface desenha (como seus shaders as declaram) são direcionais
glsl-skip-directional = precisa de uma luz direcional; as luzes que esta interface desenha (como seus shaders as declaram) são pontuais
glsl-skip-unlit = não tem luz, e seus shaders não declaram cor de luz que pudesse apagar a única luz desta interface
glsl-interface-ambiguous = { $file }: `uniform vec3 { $name };` é a luz pontual do livro, mas o livro a escreve de dois jeitos e as declarações não dizem qual: no espaço do olho (`vertex.xyz - uLightPosition`) ou no espaço do objeto (`uMVMatrix * vec4(uLightPosition, 1.0)`); o avaliador não adivinha: avalie com --interface book-point (espaço do olho) ou --interface book-point-object (espaço do objeto)
glsl-default-material-ambient = { $file }: observação: { $name ->
    [none] esta interface não tem cor ambiente do material
   *[other] seus shaders não declaram `{ $name }`
  }: avaliado com C_a = 1 (o termo ambiente é só I_a)
glsl-default-material-diffuse = { $file }: observação: { $name ->
    [none] esta interface não tem cor difusa do material
   *[other] seus shaders não declaram `{ $name }`
  }: avaliado com cor difusa do material 1
glsl-default-material-specular = { $file }: observação: { $name ->
    [none] esta interface não tem cor especular do material
   *[other] seus shaders não declaram `{ $name }`
  }: avaliado com cor especular do material 1
glsl-default-light-ambient = { $file }: observação: { $name ->
    [none] esta interface não tem luz ambiente
   *[other] seus shaders não declaram `{ $name }`
  }: avaliado sem luz ambiente (I_a = 0)
glsl-default-light-diffuse = { $file }: observação: { $name ->
    [none] esta interface não tem cor de luz para o termo difuso
   *[other] seus shaders não declaram `{ $name }`
  }: avaliado com luz branca no termo difuso
glsl-default-light-specular = { $file }: observação: { $name ->
    [none] esta interface não tem cor de luz para o termo especular
   *[other] seus shaders não declaram `{ $name }`
  }: avaliado com luz branca no termo especular
glsl-default-attenuation = { $file }: observação: esta interface não tem atenuação: sua luz pontual é avaliada sem atenuação (kc = 1, kl = kq = 0)
glsl-translation-too-large = { $file }: seu shader vira { $bytes } bytes de WGSL, mais do que os { $limit } que o corretor verifica; deixe-o mais curto (um laço em vez de cópias das mesmas linhas, uma função para o que se repete)

## O que cada nome de uma interface guarda (o `meaning` de glsl-uniform-type e glsl-attribute-type)
glsl-meaning-vertex-position = a posição do vértice, espaço do objeto
glsl-meaning-vertex-normal = a normal do vértice, espaço do objeto, de comprimento 1
glsl-meaning-model-view = M, a matriz modelview: do espaço do objeto ao espaço do olho
glsl-meaning-projection-gl = a matriz de perspectiva, convenções do OpenGL (z em [-w, w])
glsl-meaning-normal-matrix = K = (M^-1)^T, a matriz normal
glsl-meaning-view = V, a matriz da câmera: do espaço do mundo ao espaço do olho
glsl-meaning-world = W, a matriz do mundo: do espaço do objeto ao espaço do mundo
glsl-meaning-world-view-projection = P V W, do espaço do objeto ao espaço de recorte, convenções do OpenGL
glsl-meaning-world-inverse-transpose = (W^-1)^T, a matriz normal da matriz do mundo
glsl-meaning-camera-position = a posição da câmera, { glsl-space }
glsl-meaning-ambient-light = I_a, a luz ambiente da cena
glsl-meaning-material-ambient = C do termo ambiente
glsl-meaning-material-diffuse = C_m do termo difuso
glsl-meaning-material-specular = C_m do termo especular
glsl-meaning-specular-colour = C_m C_l do termo especular, numa só cor{ glsl-each }
glsl-meaning-shininess = n, o brilho
glsl-meaning-light-count = as luzes em uso, de 0 a 4
glsl-meaning-light-direction = { $sign ->
    [towards] a direção que aponta para a luz
   *[other] o sentido em que a luz viaja
  }, { glsl-space }{ glsl-each }
glsl-meaning-light-position = a posição da luz, { glsl-space }{ glsl-each }
glsl-meaning-light-homogeneous = { glsl-space }; w = 0: direcional (xyz { $sign ->
    [towards] apontando para a luz
   *[other] o sentido em que viaja
  }), w = 1: pontual{ glsl-each }
glsl-meaning-light-diffuse = C_l do termo difuso{ glsl-each }
glsl-meaning-light-specular = C_l do termo especular{ glsl-each }
glsl-meaning-light-attenuation = (kc, kl, kq): luzes pontuais são multiplicadas por 1 / (kc + kl d + kq d^2){ glsl-each }
glsl-space = { $space ->
    [object] espaço do objeto
    [world] espaço do mundo
   *[other] espaço do olho
  }
glsl-each = { $each ->
    [yes] , por luz
   *[other] {""}
  }
