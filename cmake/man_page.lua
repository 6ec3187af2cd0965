-- SPDX-License-Identifier: GPL-3.0-or-later
-- pandoc filter turning a docs/man/<tool>.md page into roff (cmake/man_pages.cmake runs it):
-- links become their text, since a manual page cannot follow ../formats.md, and table columns
-- get widths from their content that fit an 80-column terminal, so that `man --warnings` is
-- silent (pandoc gives every column of a wide pipe table the same share of 70 characters), with
-- the cells set ragged right and unhyphenated (`.na`, `.nh`): justified text in a column of 10
-- characters cannot adjust, and "--ver-tices" reads badly.
local stringify = pandoc.utils.stringify

local kWidth = 70   -- what pandoc's man writer multiplies a relative column width by
local kLine = 68    -- room for a table at 80 columns: 78 minus man's indent of 7, minus slack
local kGap = 3      -- tbl's separation between columns

function Link(link)
  return link.content
end

local function length(text)
  return utf8.len(text) or #text
end

local function longest_word(text)
  local longest = 1
  for word in text:gmatch("%S+") do
    longest = math.max(longest, length(word))
  end
  return longest
end

function Table(tbl)
  local n = #tbl.colspecs
  local explicit = false
  for _, spec in ipairs(tbl.colspecs) do
    if type(spec[2]) == "number" and spec[2] > 0 then explicit = true end
  end
  if not explicit then
    return nil  -- narrow table: tbl sizes it from the content itself
  end
  local want, need = {}, {}
  for i = 1, n do want[i], need[i] = 1, 1 end
  local function measure(rows)
    for _, row in ipairs(rows) do
      for i, cell in ipairs(row.cells) do
        cell.contents:insert(1, pandoc.RawBlock("man", ".na\n.nh"))
        if i <= n then
          local text = stringify(cell.contents)
          want[i] = math.max(want[i], length(text))
          need[i] = math.max(need[i], longest_word(text))
        end
      end
    end
  end
  measure(tbl.head.rows)
  for _, body in ipairs(tbl.bodies) do
    measure(body.head)
    measure(body.body)
  end
  local room = kLine - kGap * (n - 1)
  local sum_want, sum_need = 0, 0
  for i = 1, n do sum_want, sum_need = sum_want + want[i], sum_need + need[i] end
  local widths = {}
  for i = 1, n do
    if sum_want <= room then
      widths[i] = want[i]
    elseif sum_need >= room then
      widths[i] = need[i] * room / sum_need
    else  -- every column gets its longest word, the rest goes by how much text is left
      widths[i] = need[i] + (room - sum_need) * (want[i] - need[i]) / (sum_want - sum_need)
    end
  end
  for i = 1, n do
    tbl.colspecs[i] = {tbl.colspecs[i][1], widths[i] / kWidth}
  end
  return tbl
end
